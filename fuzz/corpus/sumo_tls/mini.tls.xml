<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T11:15:44.054650+00:00 by Eclipse SUMO sumo 1.28.0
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

<tlsStates xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tlsstates_file.xsd">
    <tlsState time="0.000" id="J1" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="0.000" id="J2" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="2.000" id="J2" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="22.000" id="J2" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="26.000" id="J2" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="28.000" id="J2" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="44.000" id="J1" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="48.000" id="J1" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="50.000" id="J1" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="61.000" id="J1" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="65.000" id="J1" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="67.000" id="J1" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="76.000" id="J2" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="80.000" id="J2" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="82.000" id="J2" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="85.000" id="J1" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="89.000" id="J1" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="91.000" id="J1" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="92.000" id="J2" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="96.000" id="J2" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="98.000" id="J2" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="118.000" id="J2" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="122.000" id="J2" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="124.000" id="J2" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="136.000" id="J1" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="140.000" id="J1" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="142.000" id="J1" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="150.000" id="J1" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="154.000" id="J1" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="156.000" id="J1" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="176.000" id="J1" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="176.000" id="J2" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="180.000" id="J1" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="180.000" id="J2" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="182.000" id="J1" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="182.000" id="J2" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="190.000" id="J2" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="194.000" id="J2" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="196.000" id="J2" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="216.000" id="J2" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="220.000" id="J2" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="222.000" id="J2" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="229.000" id="J1" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="233.000" id="J1" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="235.000" id="J1" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="243.000" id="J1" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="247.000" id="J1" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="249.000" id="J1" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="270.000" id="J1" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="271.000" id="J2" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="274.000" id="J1" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="275.000" id="J2" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="276.000" id="J1" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="277.000" id="J2" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="285.000" id="J2" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="289.000" id="J2" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="291.000" id="J2" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="311.000" id="J2" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="315.000" id="J2" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="317.000" id="J2" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="320.000" id="J1" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="324.000" id="J1" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="326.000" id="J1" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="334.000" id="J1" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="338.000" id="J1" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="340.000" id="J1" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="358.000" id="J1" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="362.000" id="J1" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="364.000" id="J1" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="365.000" id="J2" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="369.000" id="J2" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="371.000" id="J2" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="379.000" id="J2" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="383.000" id="J2" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="385.000" id="J2" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="409.000" id="J2" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="411.000" id="J1" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="413.000" id="J2" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="415.000" id="J1" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="415.000" id="J2" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="417.000" id="J1" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="425.000" id="J1" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="429.000" id="J1" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="431.000" id="J1" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="451.000" id="J1" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="455.000" id="J1" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="457.000" id="J1" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="463.000" id="J2" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="467.000" id="J2" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="469.000" id="J2" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="477.000" id="J2" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="481.000" id="J2" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="483.000" id="J2" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="504.000" id="J1" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="508.000" id="J1" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="509.000" id="J2" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="510.000" id="J1" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="513.000" id="J2" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="515.000" id="J2" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="518.000" id="J1" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="522.000" id="J1" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="524.000" id="J1" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="550.000" id="J1" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="554.000" id="J1" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="556.000" id="J1" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="563.000" id="J2" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="567.000" id="J2" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="569.000" id="J2" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="577.000" id="J2" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="581.000" id="J2" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="583.000" id="J2" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="605.000" id="J2" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="609.000" id="J2" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="611.000" id="J1" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="611.000" id="J2" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="615.000" id="J1" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="617.000" id="J1" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="625.000" id="J1" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="629.000" id="J1" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="631.000" id="J1" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="649.000" id="J1" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="653.000" id="J1" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="655.000" id="J1" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="659.000" id="J2" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="663.000" id="J2" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="665.000" id="J2" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="673.000" id="J2" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="677.000" id="J2" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="679.000" id="J2" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
</tlsStates>
