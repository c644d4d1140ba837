<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-18T02:31:07.173976+00:00 by Eclipse SUMO sumo 1.28.0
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
        <remote-port value="40313"/>
    </traci_server>

    <random_number>
        <seed value="1"/>
    </random_number>

</sumoConfiguration>
-->

<tlsStates xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tlsstates_file.xsd">
    <tlsState time="0.00" id="J1" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="0.00" id="J3" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="0.00" id="J7" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="0.00" id="J6" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="0.00" id="J2" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="0.00" id="J5" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="0.00" id="J4" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="0.00" id="J8" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="2.00" id="J2" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="4.00" id="J5" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="6.00" id="J5" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="16.00" id="J5" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="18.00" id="J4" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="20.00" id="J7" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="20.00" id="J5" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="22.00" id="J4" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="22.00" id="J5" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="22.00" id="J2" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="24.00" id="J4" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="24.00" id="J7" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="26.00" id="J7" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="26.00" id="J2" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="28.00" id="J2" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="44.00" id="J1" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="44.00" id="J5" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="46.00" id="J6" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="48.00" id="J1" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="48.00" id="J5" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="49.00" id="J8" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="50.00" id="J1" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="50.00" id="J6" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="50.00" id="J3" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="50.00" id="J5" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="52.00" id="J6" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="53.00" id="J8" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="54.00" id="J3" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="55.00" id="J8" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="56.00" id="J3" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="60.00" id="J6" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="61.00" id="J1" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="63.00" id="J8" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="64.00" id="J6" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="64.00" id="J3" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="65.00" id="J1" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="66.00" id="J6" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="67.00" id="J8" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="67.00" id="J1" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="68.00" id="J4" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="68.00" id="J3" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="69.00" id="J8" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="70.00" id="J3" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="72.00" id="J4" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="74.00" id="J4" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="75.00" id="J7" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="76.00" id="J2" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="79.00" id="J7" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="80.00" id="J2" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="81.00" id="J7" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="82.00" id="J4" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="82.00" id="J2" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="85.00" id="J1" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="86.00" id="J4" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="87.00" id="J8" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="87.00" id="J6" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="88.00" id="J4" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="89.00" id="J1" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="89.00" id="J7" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="90.00" id="J3" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="90.00" id="J2" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="91.00" id="J8" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="91.00" id="J6" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="91.00" id="J1" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="93.00" id="J6" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="93.00" id="J8" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="93.00" id="J7" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="94.00" id="J3" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="94.00" id="J2" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="95.00" id="J7" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="96.00" id="J3" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="96.00" id="J2" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="102.00" id="J5" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="106.00" id="J4" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="106.00" id="J5" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="108.00" id="J5" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="110.00" id="J4" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="112.00" id="J4" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="115.00" id="J7" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="116.00" id="J2" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="118.00" id="J5" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="119.00" id="J7" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="120.00" id="J2" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="121.00" id="J7" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="122.00" id="J5" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="122.00" id="J2" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="124.00" id="J5" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="139.00" id="J6" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="140.00" id="J1" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="142.00" id="J8" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="143.00" id="J6" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="144.00" id="J1" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="145.00" id="J6" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="146.00" id="J1" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="146.00" id="J8" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="146.00" id="J3" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="146.00" id="J5" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="148.00" id="J8" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="150.00" id="J3" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="150.00" id="J5" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="152.00" id="J3" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="152.00" id="J5" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="153.00" id="J6" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="156.00" id="J4" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="156.00" id="J1" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="156.00" id="J8" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="157.00" id="J6" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="159.00" id="J6" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="160.00" id="J4" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="160.00" id="J1" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="160.00" id="J8" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="160.00" id="J3" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="162.00" id="J1" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="162.00" id="J8" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="162.00" id="J4" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="164.00" id="J3" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="166.00" id="J3" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="170.00" id="J4" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="172.00" id="J7" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="174.00" id="J4" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="174.00" id="J2" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="176.00" id="J4" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="176.00" id="J7" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="178.00" id="J7" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="178.00" id="J2" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="180.00" id="J1" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="180.00" id="J8" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="180.00" id="J2" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="184.00" id="J6" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="184.00" id="J1" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="184.00" id="J8" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="186.00" id="J1" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="186.00" id="J8" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="186.00" id="J7" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="186.00" id="J3" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="188.00" id="J6" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="188.00" id="J2" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="190.00" id="J6" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="190.00" id="J7" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="190.00" id="J3" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="192.00" id="J7" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="192.00" id="J3" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="192.00" id="J2" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="194.00" id="J2" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="204.00" id="J5" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="205.00" id="J4" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="208.00" id="J5" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="209.00" id="J4" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="210.00" id="J5" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="211.00" id="J4" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="217.00" id="J2" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="220.00" id="J5" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="221.00" id="J7" programID="ecodrive" phase="7" state="yyyrrrryyyrrrr"/>
    <tlsState time="221.00" id="J2" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="223.00" id="J2" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="224.00" id="J5" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="225.00" id="J7" programID="ecodrive" phase="8" state="rrrrrrrrrrrrrr"/>
    <tlsState time="226.00" id="J5" programID="ecodrive" phase="6" state="GGgrrrrGGgrrrr"/>
    <tlsState time="227.00" id="J7" programID="ecodrive" phase="0" state="rrrGGGrrrrGGGr"/>
    <tlsState time="230.00" id="J8" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="234.00" id="J8" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="236.00" id="J6" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="236.00" id="J8" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="240.00" id="J6" programID="ecodrive" phase="2" state="rrrrrrrrrrrrrr"/>
    <tlsState time="242.00" id="J6" programID="ecodrive" phase="3" state="rrrrrrGrrrrrrG"/>
    <tlsState time="244.00" id="J8" programID="ecodrive" phase="4" state="rrrrrryrrrrrry"/>
    <tlsState time="248.00" id="J8" programID="ecodrive" phase="5" state="rrrrrrrrrrrrrr"/>
    <tlsState time="248.00" id="J3" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="250.00" id="J1" programID="ecodrive" phase="1" state="rrryyyrrrryyyr"/>
    <tlsState time="250.00" id="J8" programID="ecodrive