<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-18T01:58:55.135628+00:00 by Eclipse SUMO sumo 1.28.0
<sumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">

    <input>
        <net-file value="data/cosim/corridor/corridor.net.xml"/>
        <route-files value="data/cosim/corridor/corridor.rou.xml"/>
        <additional-files value="data/cosim/corridor/tls.add.xml"/>
    </input>

    <output>
        <save-state.precision value="9"/>
    </output>

    <time>
        <begin value="0"/>
        <end value="3600"/>
        <step-length value="0.1"/>
    </time>

    <processing>
        <collision.action value="warn"/>
        <collision.check-junctions value="true"/>
        <collision.mingap-factor value="0"/>
        <time-to-teleport value="-1"/>
        <default.speeddev value="0.05"/>
    </processing>

    <report>
        <duration-log.disable value="true"/>
        <no-step-log value="true"/>
    </report>

    <traci_server>
        <remote-port value="34615"/>
    </traci_server>

    <random_number>
        <seed value="1"/>
    </random_number>

</sumoConfiguration>
