<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T11:15:44.050693+00:00 by Eclipse SUMO sumo 1.28.0
<sumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">

    <input>
        <net-file value="corridor.net.xml"/>
        <route-files value="corridor.rou.xml"/>
        <additional-files value="tls.add.xml"/>
    </input>

    <output>
        <precision value="4"/>
        <fcd-output value="fcd.xml.gz"/>
        <fcd-output.attributes value="id,lane,pos,speed,acceleration"/>
        <tripinfo-output value="tripinfo.xml"/>
    </output>

    <time>
        <begin value="0"/>
        <end value="700"/>
        <step-length value="0.1"/>
    </time>

    <processing>
        <collision.action value="warn"/>
        <time-to-teleport value="-1"/>
        <default.speeddev value="0.05"/>
    </processing>

    <report>
        <duration-log.statistics value="true"/>
        <no-step-log value="true"/>
    </report>

    <fcd_device>
        <device.fcd.explicit value="lead00,lead01,lead02,lead03"/>
    </fcd_device>

    <tripinfo_device>
        <device.tripinfo.explicit value="lead00,lead01,lead02,lead03"/>
    </tripinfo_device>

    <random_number>
        <seed value="20261213"/>
    </random_number>

</sumoConfiguration>
-->

<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.000"/>
    <timestep time="0.100"/>
    <timestep time="0.200"/>
    <timestep time="0.300"/>
    <timestep time="0.400"/>
    <timestep time="0.500"/>
    <timestep time="0.600"/>
    <timestep time="0.700"/>
    <timestep time="0.800"/>
    <timestep time="0.900"/>
    <timestep time="1.000"/>
    <timestep time="1.100"/>
    <timestep time="1.200"/>
    <timestep time="1.300"/>
    <timestep time="1.400"/>
    <timestep time="1.500"/>
    <timestep time="1.600"/>
    <timestep time="1.700"/>
    <timestep time="1.800"/>
    <timestep time="1.900"/>
    <timestep time="2.000"/>
    <timestep time="2.100"/>
    <timestep time="2.200"/>
    <timestep time="2.300"/>
    <timestep time="2.400"/>
    <timestep time="2.500"/>
    <timestep time="2.600"/>
    <timestep time="2.700"/>
    <timestep time="2.800"/>
    <timestep time="2.900"/>
    <timestep time="3.000"/>
    <timestep time="3.100"/>
    <timestep time="3.200"/>
    <timestep time="3.300"/>
    <timestep time="3.400"/>
    <timestep time="3.500"/>
    <timestep time="3.600"/>
    <timestep time="3.700"/>
    <timestep time="3.800"/>
    <timestep time="3.900"/>
    <timestep time="4.000"/>
    <timestep time="4.100"/>
    <timestep time="4.200"/>
    <timestep time="4.300"/>
    <timestep time="4.400"/>
    <timestep time="4.500"/>
    <timestep time="4.600"/>
    <timestep time="4.700"/>
    <timestep time="4.800"/>
    <timestep time="4.900"/>
    <timestep time="5.000"/>
    <timestep time="5.100"/>
    <timestep time="5.200"/>
    <timestep time="5.300"/>
    <timestep time="5.400"/>
    <timestep time="5.500"/>
    <timestep time="5.600"/>
    <timestep time="5.700"/>
    <timestep time="5.800"/>
    <timestep time="5.900"/>
    <timestep time="6.000"/>
    <timestep time="6.100"/>
    <timestep time="6.200"/>
    <timestep time="6.300"/>
    <timestep time="6.400"/>
    <timestep time="6.500"/>
    <timestep time="6.600"/>
    <timestep time="6.700"/>
    <timestep time="6.800"/>
    <timestep time="6.900"/>
    <timestep time="7.000"/>
    <timestep time="7.100"/>
    <timestep time="7.200"/>
    <timestep time="7.300"/>
    <timestep time="7.400"/>
    <timestep time="7.500"/>
    <timestep time="7.600"/>
    <timestep time="7.700"/>
    <timestep time="7.800"/>
    <timestep time="7.900"/>
    <timestep time="8.000"/>
    <timestep time="8.100"/>
    <timestep time="8.200"/>
    <timestep time="8.300"/>
    <timestep time="8.400"/>
    <timestep time="8.500"/>
    <timestep time="8.600"/>
    <timestep time="8.700"/>
    <timestep time="8.800"/>
    <timestep time="8.900"/>
    <timestep time="9.000"/>
    <timestep time="9.100"/>
    <timestep time="9.200"/>
    <timestep time="9.300"/>
    <timestep time="9.400"/>
    <timestep time="9.500"/>
    <timestep time="9.600"/>
    <timestep time="9.700"/>
    <timestep time="9.800"/>
    <timestep time="9.900"/>
    <timestep time="10.000"/>
    <timestep time="10.100"/>
    <timestep time="10.200"/>
    <timestep time="10.300"/>
    <timestep time="10.400"/>
    <timestep time="10.500"/>
    <timestep time="10.600"/>
    <timestep time="10.700"/>
    <timestep time="10.800"/>
    <timestep time="10.900"/>
    <timestep time="11.000"/>
    <timestep time="11.100"/>
    <timestep time="11.200"/>
    <timestep time="11.300"/>
    <timestep time="11.400"/>
    <timestep time="11.500"/>
    <timestep time="11.600"/>
    <timestep time="11.700"/>
    <timestep time="11.800"/>
    <timestep time="11.900"/>
    <timestep time="12.000"/>
    <timestep time="12.100"/>
    <timestep time="12.200"/>
    <timestep time="12.300"/>
    <timestep time="12.400"/>
    <timestep time="12.500"/>
    <timestep time="12.600"/>
    <timestep time="12.700"/>
    <timestep time="12.800"/>
    <timestep time="12.900"/>
    <timestep time="13.000"/>
    <timestep time="13.100"/>
    <timestep time="13.200"/>
    <timestep time="13.300"/>
    <timestep time="13.400"/>
    <timestep time="13.500"/>
    <timestep time="13.600"/>
    <timestep time="13.700"/>
    <timestep time="13.800"/>
    <timestep time="13.900"/>
    <timestep time="14.000"/>
    <timestep time="14.100"/>
    <timestep time="14.200"/>
    <timestep time="14.300"/>
    <timestep time="14.400"/>
    <timestep time="14.500"/>
    <timestep time="14.600"/>
    <timestep time="14.700"/>
    <timestep time="14.800"/>
    <timestep time="14.900"/>
    <timestep time="15.000"/>
    <timestep time="15.100"/>
    <timestep time="15.200"/>
    <timestep