<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T11:15:43.738681+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="corridor.nod.xml"/>
        <edge-files value="corridor.edg.xml"/>
    </input>

    <output>
        <output-file value="corridor.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <tls_building>
        <tls.default-type value="actuated"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,400.00" convBoundary="0.00,0.00,1300.00,800.00" origBoundary="0.00,-400.00,1300.00,400.00" projParameter="!"/>

    <edge id=":E_J2.-60_0" function="internal">
        <lane id=":E_J2.-60_0_0" index="0" speed="20.00" length="8.27" shape="964.00,408.00,1.16 abc"/>
        <lane id=":E_J2.-60_0_1" index="1" speed="20.00" length="8.27" shape="964.00,404.80,1.16 956.00,404.80,1.14"/>
        <lane id=":E_J2.-60_0_2" index="2" speed="20.00" length="8.27" shape="964.00,404.80,1.16 961.54,404.30,1.15 960.00,403.20,1.15 958.46,402.10,1.15 956.00,401.60,1.14"/>
    </edge>
    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="7.33" length="11.73" shape="418.40,413.60,3.00 418.05,409.75,2.98 417.00,407.00,2.97 415.25,405.35,2.96 412.80,404.80,2.95"/>
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="13.89" length="27.20" shape="418.40,413.60,3.00 418.40,386.40,3.00"/>
    </edge>
    <edge id=":J1_2" function="internal">
        <lane id=":J1_2_0" index="0" speed="9.94" length="8.55" shape="418.40,413.60,3.00 418.95,405.55,2.99 419.08,405.09,2.99"/>
    </edge>
    <edge id=":J1_14" function="internal">
        <lane id=":J1_14_0" index="0" speed="9.94" length="13.93" shape="419.08,405.09,2.99 420.60,399.80,2.98 423.35,396.35,2.98 427.20,395.20,2.97"/>
    </edge>
    <edge id=":J1_3" function="internal">
        <lane id=":J1_3_0" index="0" speed="6.51" length="9.03" shape="427.20,408.00,2.97 424.75,408.35,2.98 423.00,409.40,2.98 421.95,411.15,2.99 421.60,413.60,3.00"/>
    </edge>
    <edge id=":J1_4" function="internal">
        <lane id=":J1_4_0" index="0" speed="20.00" length="14.86" shape="427.20,408.00,2.97 422.88,407.50,2.96 420.00,406.40,2.96 417.12,405.30,2.95 412.80,404.80,2.95"/>
        <lane id=":J1_4_1" index="1" speed="20.00" length="14.86" shape="427.20,404.80,2.97 422.88,404.30,2.96 420.00,403.20,2.96 417.12,402.10,2.95 412.80,401.60,2.95"/>
    </edge>
    <edge id=":J1_6" function="internal">
        <lane id=":J1_6_0" index="0" speed="9.32" length="7.76" shape="427.20,401.60,2.97 423.35,400.65,2.98 420.72,397.92,2.98"/>
    </edge>
    <edge id=":J1_15" function="internal">
        <lane id=":J1_15_0" index="0" speed="9.32" length="11.87" shape="420.72,397.92,2.98 420.60,397.80,2.98 418.95,393.05,2.99 418.40,386.40,3.00"/>
    </edge>
    <edge id=":J1_7" function="internal">
        <lane id=":J1_7_0" index="0" speed="6.51" length="9.03" shape="421.60,386.40,3.00 421.95,388.85,2.99 423.00,390.60,2.98 424.75,391.65,2.98 427.20,392.00,2.97"/>
    </edge>
    <edge id=":J1_8" function="internal">
        <lane id=":J1_8_0" index="0" speed="13.89" length="27.20" shape="421.60,386.40,3.00 421.60,413.60,3.00"/>
    </edge>
    <edge id=":J1_9" function="internal">
        <lane id=":J1_9_0" index="0" speed="9.32" length="7.05" shape="421.60,386.40,3.00 421.05,393.05,2.98 420.92,393.41,2.98"/>
    </edge>
    <edge id=":J1_16" function="internal">
        <lane id=":J1_16_0" index="0" speed="9.32" length="12.57" shape="420.92,393.41,2.98 419.40,397.80,2.97 416.65,400.65,2.96 412.80,401.60,2.95"/>
    </edge>
    <edge id=":J1_10" function="internal">
        <lane id=":J1_10_0" index="0" speed="6.51" length="9.03" shape="412.80,392.00,2.95 415.25,391.65,2.96 417.00,390.60,2.97 418.05,388.85,2.99 418.40,386.40,3.00"/>
    </edge>
    <edge id=":J1_11" function="internal">
        <lane id=":J1_11_0" index="0" speed="20.00" length="14.40" shape="412.80,392.00,2.95 427.20,392.00,2.97"/>
        <lane id=":J1_11_1" index="1" speed="20.00" length="14.40" shape="412.80,395.20,2.95 427.20,395.20,2.97"/>
    </edge>
    <edge id=":J1_13" function="internal">
        <lane id=":J1_13_0" index="0" speed="9.32" length="3.97" shape="412.80,398.40,2.95 416.65,399.35,2.96"/>
    </edge>
    <edge id=":J1_17" function="internal">
        <lane id=":J1_17_0" index="0" speed="9.32" length="15.66" shape="416.65,399.35,2.96 419.40,402.20,2.97 421.05,406.95,2.98 421.60,413.60,3.00"/>
    </edge>
    <edge id=":J1_J2.-60_0" function="internal">
        <lane id=":J1_J2.-60_0_0" index="0" speed="20.00" length="8.27" shape="836.00,392.00,1.27 844.00,392.00,1.23"/>
        <lane id=":J1_J2.-60_0_1" index="1" speed="20.00" length="8.27" shape="836.00,395.20,1.27 844.00,395.20,1.23"/>
        <lane id=":J1_J2.-60_0_2" index="2" speed="20.00" length="8.27" shape="836.00,395.20,1.27 838.46,395.70,1.26 840.00,396.80,1.25 841.54,397.90,1.24 844.00,398.40,1.23"/>
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" speed="6.51" length="9.03" shape="898.40,413.60,1.00 898.05,411.15,1.01 897.00,409.40,1.02 895.25,408.35,1.02 892.80,408.00,1.03"/>
    </edge>
    <edge id=":J2_1" function="internal">
        <lane id=":J2_1_0" index="0" speed="13.89" length="27.20" shape="898.40,413.60,1.00 898.40,386.40,1.00"/>
    </edge>
    <edge id=":J2_2" function="internal">
        <lane id=":J2_2_0" index="0" speed="9.32" length="7.05" shape="898.40,413.60,1.00 898.95,406.95,1.01 899.08,406.59,1.01"/>
    </edge>
    <edge id=":J2_14" function="internal">
        <lane id=":J2_14_0" index="0" speed="9.32" length="12.57" shape="899.08,406.59,1.01 900.60,402.20,1.01 903.35,399.35,1.01 907.20,398.40,1.02"/>
    </edge>
    <edge id=":J2_3" function="internal">
        <lane id=":J2_3_0" index="0" speed="6.51" length="9.03" shape="907.20,408.00,1.02 904.75,408.35,1.01 903.00,409.40,1.01 901.95,411.15,1.00 901.60,413.60,1.00"/>
    </edge>
    <edge id=":J2_4" function="internal">
        <lane id=":J2_4_0" index="0" speed="20.00" length="14.40" shape="907.20,408.00,1.02 892.80,408.00,1.03"/>
        <lane id=":J2_4_1" index="1" speed="20.00" length="14.40" shape="907.20,404.80,1.02 892.80,404.80,1.03"/>
    </edge>
    <edge id=":J2_6" function="internal">
        <lane id=":J2_6_0" index="0" speed="9.32" length="3.97" shape="907.20,401.60,1.02 903.35,400.65,1.01"/>
    </edge>
    <edge id=":J2_15" function="internal">
        <lane id=":J2_15_0" index="0" speed="9.32" length="15.66" shape="903.35,400.65,1.01 900.60,397.80,1.01 898.95,393.05,1.01 898.40,386.40,1.00"/>
    </edge>
    <edge id=":J2_7" function="internal">
        <lane id=":J2_7_0" index="0" speed="7.33" length="11.73" shape="901.60,386.40,1.00 901.95,390.25,1.01 903.00,393.00,1.01 904.75,394.65,1.01 907.20,395.20,1.02"/>
    </edge>
    <edge id=":J2_8" function="internal">
        <lane id=":J2_8_0" index="0" speed="13.89" length="27.20" shape="901.60,386.40,1.00 901.60,413.60,1.00"/>
    </edge>
    <edge id=":J2_9" function="internal">
        <lane id=":J2_9_0" index="0" speed="9.94" length="8.55" shape="901.60,386.40,1.00 901.05,394.45,1.01 900.92,394.91,1.01"/>
    </edge>
    <edge id=":J2_16" function="internal">
        <lane id=":J2_16_0" index="0" speed="9.94" length="13.93" shape="900.92,394.91,1.01 899.40,400.20,1.02 896.65,403.65,1.02 892.80,404.80,1.03"/>
    </edge>
    <edge id=":J2_10" function="internal">
        <lane id=":J2_10_0" index="0" speed="6.51" length="9.03" shape="892.80,392.00,1.03 895.25,391.65,1.02 897.00,390.60,1.02 898.05,388.85,1.01 898.40,386.40,1.00"/>
    </edge>
    <edge id=":J2_11" function="internal">
        <lane id=":J2_11_0" index="0" speed="20.00" length="14.86" shape="892.80,392.00,1.03 897.12,392.50,1.03 900.00,393.60,1.02 902.88,394.70,1.02 907.20,395.20,1.02"/>
        <lane id=":J2_11_1" index="1" speed="20.00" length="14.86" shape="892.80,395.20,1.03 897.12,395.70,1.03 900.00,396.80,1.02 902.88,397.90,1.02 907.20,398.40,1.02"/>
    </edge>
    <edge id=":J2_13" function="internal">
        <lane id=":J2_13_0" index="0" speed="9.32" length="7.76" shape="892.80,398.40,1.03 896.65,399.35,1.02 899.28,402.08,1.02"/>
    </edge>
    <edge id=":J2_17" function="internal">
        <lane id=":J2_17_0" index="0" speed="9.32" length="11.87" shape="899.28,402.08,1.02 899.40,402.20,1.02 901.05,406.95,1.01 901.60,413.60,1.00"/>
    </edge>
    <edge id=":J2_J1.-60_0" function="internal">
        <lane id=":J2_J1.-60_0_0" index="0" speed="20.00" length="8.27" shape="484.00,408.00,2.73 476.00,408.00,2.77"/>
        <lane id=":J2_J1.-60_0_1" index="1" speed="20.00" length="8.27" shape="484.00,404.80,2.73 476.00,404.80,2.77"/>
        <lane id=":J2_J1.-60_0_2" index="2" speed="20.00" length="8.27" shape="484.00,404.80,2.73 481.54,404.30,2.74 480.00,403.20,2.75 478.46,402.10,2.76 476.00,401.60,2.77"/>
    </edge>
    <edge id=":W_J1.-60_0" function="internal">
        <lane id=":W_J1.-60_0_0" index="0" speed="20.00" length="8.27" shape="356.00,392.00,2.54 364.00,392.00,2.60"/>
        <lane id=":W_J1.-60_0_1" index="1" speed="20.00" length="8.27" shape="356.00,395.20,2.54 364.00,395.20,2.60"/>
        <lane id=":W_J1.-60_0_2" index="2" speed="20.00" length="8.27" shape="356.00,395.20,2.54 358.46,395.70,2.56 360.00,396.80,2.57 361.54,397.90,2.58 364.00,398.40,2.60"/>
    </edge>

    <edge id="E_J2" from="E" to="E_J2.-60" priority="-1" shape="1300.00,403.20,2.00 960.00,403.20,1.15">
        <lane id="E_J2_0" index="0" speed="20.00" length="336.00" shape="1300.00,408.00,2.00 964.00,408.00,1.16"/>
        <lane id="E_J2_1" index="1" speed="20.00" length="336.00" shape="1300.00,404.80,2.00 964.00,404.80,1.16"/>
    </edge>
    <edge id="E_J2.-60" from="E_J2.-60" to="J2" priority="-1">
        <lane id="E_J2.-60_0" index="0" speed="20.00" length="48.80" shape="956.00,408.00,1.14 907.20,408.00,1.02"/>
        <lane id="E_J2.-60_1" index="1" speed="20.00" length="48.80" shape="956.00,404.80,1.14 907.20,404.80,1.02"/>
        <lane id="E_J2.-60_2" index="2" speed="20.00" length="48.80" shape="956.00,401.60,1.14 907.20,401.60,1.02"/>
    </edge>
    <edge id="J1_J2" from="J1" to="J1_J2.-60" priority="-1" shape="420.00,396.80,3.00 840.00,396.80,1.25">
        <lane id="J1_J2_0" index="0" speed="20.00" length="408.80" shape="427.20,392.00,2.97 836.00,392.00,1.27"/>
        <lane id="J1_J2_1" index="1" speed="20.00" length="408.80" shape="427.20,395.20,2.97 836.00,395.20,1.27"/>
    </edge>
    <edge id="J1_J2.-60" from="J1_J2.-60" to="J2" priority="-1">
        <lane id="J1_J2.-60_0" index="0" speed="20.00" length="48.80" shape="844.00,392.00,1.23 892.80,392.00,1.03"/>
        <lane id="J1_J2.-60_1" index="1" speed="20.00" length="48.80" shape="844.00,395.20,1.23 892.80,395.20,1.03"/>
        <lane id="J1_J2.-60_2" index="2" speed="20.00" length="48.80" shape="844.00,398.40,1.23 892.80,398.40,1.03"/>
    </edge>
    <edge id="J1_N1" from="J1" to="N1" priority="-1">
        <lane id="J1_N1_0" index="0" speed="13.89" length="386.40" shape="421.60,413.60,3.00 421.60,800.00,3.00"/>
    </edge>
    <edge id="J1_S1" from="J1" to="S1" priority="-1">
        <lane id="J1_S1_0" index="0" speed="13.89" length="386.40" shape="418.40,386.40,3.00 418.40,0.00,3.00"/>
    </edge>
    <edge id="J1_W" from="J1" to="W" priority="-1">
        <lane id="J1_W_0" index="0" speed="20.00" length="412.81" shape="412.80,404.80,2.95 -0.00,404.80,-0.00"/>
        <lane id="J1_W_1" index="1" speed="20.00" length="412.81" shape="412.80,401.60,2.95 -0.00,401.60,-0.00"/>
    </edge>
    <edge id="J2_E" from="J2" to="E" priority="-1">
        <lane id="J2_E_0" index="0" speed="20.00" length="392.80" shape="907.20,395.20,1.02 1300.00,395.20,2.00"/>
        <lane id="J2_E_1" index="1" speed="20.00" length="392.80" shape="907.20,398.40,1.02 1300.00,398.40,2.00"/>
    </edge>
    <edge id="J2_J1" from="J2" to="J2_J1.-60" priority="-1" shape="900.00,403.20,1.00 480.00,403.20,2.75">
        <lane id="J2_J1_0" index="0" speed="20.00" length="408.80" shape="892.80,408.00,1.03 484.00,408.00,2.73"/>
        <lane id="J2_J1_1" index="1" speed="20.00" length="408.80" shape="892.80,404.80,1.03 484.00,404.80,2.73"/>
    </edge>
    <edge id="J2_J1.-60" from="J2_J1.-60" to="J1" priority="-1">
        <lane id="J2_J1.-60_0" index="0" speed="20.00" length="48.80" shape="476.00,408.00,2.77 427.20,408.00,2.97"/>
        <lane id="J2_J1.-60_1" index="1" speed="20.00" length="48.80" shape="476.00,404.80,2.77 427.20,404.80,2.97"/>
        <lane id="J2_J1.-60_2" index="2" speed="20.00" length="48.80" shape="476.00,401.60,2.77 427.20,401.60,2.97"/>
    </edge>
    <edge id="J2_N2" from="J2" to="N2" priority="-1">
        <lane id="J2_N2_0" index="0" speed="13.89" length="386.40" shape="901.60,413.60,1.00 901.60,800.00,1.00"/>
    </edge>
    <edge id="J2_S2" from="J2" to="S2" priority="-1">
        <lane id="J2_S2_0" index="0" speed="13.89" length="386.40" shape="898.40,386.40,1.00 898.40,0.00,1.00"/>
    </edge>
    <edge id="N1_J1" from="N1" to="J1" priority="-1">
        <lane id="N1_J1_0" index="0" speed="13.89" length="386.40" shape="418.40,800.00,3.00 418.40,413.60,3.00"/>
    </edge>
    <edge id="N2_J2" from="N2" to="J2" priority="-1">
        <lane id="N2_J2_0" index="0" speed="13.89" length="386.40" shape="898.40,800.00,1.00 898.40,413.60,1.00"/>
    </edge>
    <edge id="S1_J1" from="S1" to="J1" priority="-1">
        <lane id="S1_J1_0" index="0" speed="13.89" length="386.40" shape="421.60,0.00,3.00 421.60,386.40,3.00"/>
    </edge>
    <edge id="S2_J2" from="S2" to="J2" priority="-1">
        <lane id="S2_J2_0" index="0" speed="13.89" length="386.40" shape="901.60,0.00,1.00 901.60,386.40,1.00"/>
    </edge>
    <edge id="W_J1" from="W" to="W_J1.-60" priority="-1" shape="0.00,396.80 360.00,396.80,2.57">
        <lane id="W_J1_0" index="0" speed="20.00" length="356.01" shape="0.00,392.00 356.00,392.00,2.54"/>
        <lane id="W_J1_1" index="1" speed="20.00" length="356.01" shape="0.00,395.20 356.00,395.20,2.54"/>
    </edge>
    <edge id="W_J1.-60" from="W_J1.-60" to="J1" priority="-1">
        <lane id="W_J1.-60_0" index="0" speed="20.00" length="48.80" shape="364.00,392.00,2.60 412.80,392.00,2.95"/>
        <lane id="W_J1.-60_1" index="1" speed="20.00" length="48.80" shape="364.00,395.20,2.60 412.80,395.20,2.95"/>
        <lane id="W_J1.-60_2" index="2" speed="20.00" length="48.80" shape="364.00,398.40,2.60 412.80,398.40,2.95"/>
    </edge>

    <tlLogic id="J1" type="actuated" programID="0" offset="0">
        <phase duration="35" state="rrrGGGrrrrGGGr" minDur="9" maxDur="50"/>
        <phase duration="5"  state="rrryyyrrrryyyr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrG" minDur="9" maxDur="50"/>
        <phase duration="5"  state="rrrrrryrrrrrry"/>
        <phase duration="34" state="GGgrrrrGGgrrrr" minDur="5" maxDur="50"/>
        <phase duration="5"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="J2" type="actuated" programID="0" offset="0">
        <phase duration="35" state="rrrGGGrrrrGGGr" minDur="9" maxDur="50"/>
        <phase duration="5"  state="rrryyyrrrryyyr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrG" minDur="9" maxDur="50"/>
        <phase duration="5"  state="rrrrrryrrrrrry"/>
        <phase duration="34" state="GGgrrrrGGgrrrr" minDur="5" maxDur="50"/>
        <phase duration="5"  state="yyyrrrryyyrrrr"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="1300.00" y="400.00" z="2.00" incLanes="J2_E_0 J2_E_1" intLanes="" shape="1300.00,403.20,2.00 1300.00,393.60,2.00 1300.00,400.00,2.00"/>
    <junction id="E_J2.-60" type="priority" x="960.00" y="400.00" z="1.15" incLanes="E_J2_0 E_J2_1" intLanes=":E_J2.-60_0_0 :E_J2.-60_0_1 :E_J2.-60_0_2" shape="964.00,409.60,1.15 964.00,403.20,1.15 960.97,402.37,1.15 959.03,400.83,1.15 957.79,400.24,1.15 956.00,400.00,1.15 956.00,409.60,1.15">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J1" type="traffic_light" x="420.00" y="400.00" z="3.00" incLanes="N1_J1_0 J2_J1.-60_0 J2_J1.-60_1 J2_J1.-60_2 S1_J1_0 W_J1.-60_0 W_J1.-60_1 W_J1.-60_2" intLanes=":J1_0_0 :J1_1_0 :J1_14_0 :J1_3_0 :J1_4_0 :J1_4_1 :J1_15_0 :J1_7_0 :J1_8_0 :J1_16_0 :J1_10_0 :J1_11_0 :J1_11_1 :J1_17_0" shape="416.80,413.60,3.00 423.20,413.60,3.00 423.64,411.38,3.00 424.20,410.60,3.00 424.98,410.04,3.00 425.98,409.71,3.00 427.20,409.60,3.00 427.20,390.40,3.00 424.98,389.96,3.00 424.20,389.40,3.00 423.64,388.62,3.00 423.31,387.62,3.00 423.20,386.40,3.00 416.80,386.40,3.00 416.36,388.62,3.00 415.80,389.40,3.00 415.02,389.96,3.00 414.02,390.29,3.00 412.80,390.40,3.00 412.80,406.40,3.00 415.02,407.20,3.00 415.80,408.20,3.00 416.36,409.60,3.00 416.69,411.40,3.00">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11101101110000" foes="11101101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110110" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="J1_J2.-60" type="priority" x="840.00" y="400.00" z="1.25" incLanes="J1_J2_0 J1_J2_1" intLanes=":J1_J2.-60_0_0 :J1_J2.-60_0_1 :J1_J2.-60_0_2" shape="844.00,400.00,1.25 844.00,390.40,1.25 836.00,390.40,1.25 836.00,396.80,1.25 839.03,397.63,1.25 840.97,399.17,1.25 842.21,399.76,1.25">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2" type="traffic_light" x="900.00" y="400.00" z="1.00" incLanes="N2_J2_0 E_J2.-60_0 E_J2.-60_1 E_J2.-60_2 S2_J2_0 J1_J2.-60_0 J1_J2.-60_1 J1_J2.-60_2" intLanes=":J2_0_0 :J2_1_0 :J2_14_0 :J2_3_0 :J2_4_0 :J2_4_1 :J2_15_0 :J2_7_0 :J2_8_0 :J2_16_0 :J2_10_0 :J2_11_0 :J2_11_1 :J2_17_0" shape="896.80,413.60,1.00 903.20,413.60,1.00 903.64,411.38,1.00 904.20,410.60,1.00 904.98,410.04,1.00 905.98,409.71,1.00 907.20,409.60,1.00 907.20,393.60,1.00 904.98,392.80,1.00 904.20,391.80,1.00 903.64,390.40,1.00 903.31,388.60,1.00 903.20,386.40,1.00 896.80,386.40,1.00 896.36,388.62,1.00 895.80,389.40,1.00 895.02,389.96,1.00 894.02,390.29,1.00 892.80,390.40,1.00 892.80,409.60,1.00 895.02,410.04,1.00 895.80,410.60,1.00 896.36,411.38,1.00 896.69,412.38,1.00">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11101101110000" foes="11101101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110110" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="J2_J1.-60" type="priority" x="480.00" y="400.00" z="2.75" incLanes="J2_J1_0 J2_J1_1" intLanes=":J2_J1.-60_0_0 :J2_J1.-60_0_1 :J2_J1.-60_0_2" shape="484.00,409.60,2.75 484.00,403.20,2.75 480.97,402.37,2.75 479.03,400.83,2.75 477.79,400.24,2.75 476.00,400.00,2.75 476.00,409.60,2.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="N1" type="dead_end" x="420.00" y="800.00" z="3.00" incLanes="J1_N1_0" intLanes="" shape="420.00,800.00,3.00 423.20,800.00,3.00 420.00,800.00,3.00"/>
    <junction id="N2" type="dead_end" x="900.00" y="800.00" z="1.00" incLanes="J2_N2_0" intLanes="" shape="900.00,800.00,1.00 903.20,800.00,1.00 900.00,800.00,1.00"/>
    <junction id="S1" type="dead_end" x="420.00" y="0.00" z="3.00" incLanes="J1_S1_0" intLanes="" shape="420.00,0.00,3.00 416.80,0.00,3.00 420.00,0.00,3.00"/>
    <junction id="S2" type="dead_end" x="900.00" y="0.00" z="1.00" incLanes="J2_S2_0" intLanes="" shape="900.00,0.00,1.00 896.80,0.00,1.00 900.00,0.00,1.00"/>
    <junction id="W" type="dead_end" x="0.00" y="400.00" incLanes="J1_W_0 J1_W_1" intLanes="" shape="0.00,396.80 -0.00,406.40 -0.00,400.00"/>
    <junction id="W_J1.-60" type="priority" x="360.00" y="400.00" z="2.57" incLanes="W_J1_0 W_J1_1" intLanes=":W_J1.-60_0_0 :W_J1.-60_0_1 :W_J1.-60_0_2" shape="364.00,400.00,2.57 364.00,390.40,2.57 356.00,390.40,2.57 356.00,396.80,2.57 359.03,397.63,2.57 360.97,399.17,2.57 362.21,399.76,2.57">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>

    <junction id=":J1_14_0" type="internal" x="419.08" y="405.09" z="2.99" incLanes=":J1_2_0 S1_J1_0" intLanes=":J1_4_0 :J1_4_1 :J1_6_0 :J1_7_0 :J1_8_0 :J1_11_0 :J1_11_1 :J1_13_0"/>
    <junction id=":J1_15_0" type="internal" x="420.72" y="397.92" z="2.98" incLanes=":J1_6_0 W_J1.-60_0 W_J1.-60_1" intLanes=":J1_1_0 :J1_2_0 :J1_8_0 :J1_9_0 :J1_10_0 :J1_11_0 :J1_11_1"/>
    <junction id=":J1_16_0" type="internal" x="420.92" y="393.41" z="2.98" incLanes=":J1_9_0 N1_J1_0" intLanes=":J1_0_0 :J1_1_0 :J1_4_0 :J1_4_1 :J1_6_0 :J1_11_0 :J1_11_1 :J1_13_0"/>
    <junction id=":J1_17_0" type="internal" x="416.65" y="399.35" z="2.96" incLanes=":J1_13_0 J2_J1.-60_0 J2_J1.-60_1" intLanes=":J1_1_0 :J1_2_0 :J1_3_0 :J1_4_0 :J1_4_1 :J1_8_0 :J1_9_0"/>
    <junction id=":J2_14_0" type="internal" x="899.08" y="406.59" z="1.01" incLanes=":J2_2_0 S2_J2_0" intLanes=":J2_4_0 :J2_4_1 :J2_6_0 :J2_7_0 :J2_8_0 :J2_11_0 :J2_11_1 :J2_13_0"/>
    <junction id=":J2_15_0" type="internal" x="903.35" y="400.65" z="1.01" incLanes=":J2_6_0 J1_J2.-60_0 J1_J2.-60_1" intLanes=":J2_1_0 :J2_2_0 :J2_8_0 :J2_9_0 :J2_10_0 :J2_11_0 :J2_11_1"/>
    <junction id=":J2_16_0" type="internal" x="900.92" y="394.91" z="1.01" incLanes=":J2_9_0 N2_J2_0" intLanes=":J2_0_0 :J2_1_0 :J2_4_0 :J2_4_1 :J2_6_0 :J2_11_0 :J2_11_1 :J2_13_0"/>
    <junction id=":J2_17_0" type="internal" x="899.28" y="402.08" z="1.02" incLanes=":J2_13_0 E_J2.-60_0 E_J2.-60_1" intLanes=":J2_1_0 :J2_2_0 :J2_3_0 :J2_4_0 :J2_4_1 :J2_8_0 :J2_9_0"/>

    <connection from="E_J2" to="E_J2.-60" fromLane="0" toLane="0" via=":E_J2.-60_0_0" dir="s" state="M"/>
    <connection from="E_J2" to="E_J2.-60" fromLane="1" toLane="1" via=":E_J2.-60_0_1" dir="s" state="M"/>
    <connection from="E_J2" to="E_J2.-60" fromLane="1" toLane="2" via=":E_J2.-60_0_2" dir="s" state="M"/>
    <connection from="E_J2.-60" to="J2_N2" fromLane="0" toLane="0" via=":J2_3_0" tl="J2" linkIndex="3" dir="r" state="O"/>
    <connection from="E_J2.-60" to="J2_J1" fromLane="0" toLane="0" via=":J2_4_0" tl="J2" linkIndex="4" dir="s" state="O"/>
    <connection from="E_J2.-60" to="J2_J1" fromLane="1" toLane="1" via=":J2_4_1" tl="J2" linkIndex="5" dir="s" state="O"/>
    <connection from="E_J2.-60" to="J2_S2" fromLane="2" toLane="0" via=":J2_6_0" tl="J2" linkIndex="6" dir="l" state="o"/>
    <connection from="J1_J2" to="J1_J2.-60" fromLane="0" toLane="0" via=":J1_J2.-60_0_0" dir="s" state="M"/>
    <connection from="J1_J2" to="J1_J2.-60" fromLane="1" toLane="1" via=":J1_J2.-60_0_1" dir="s" state="M"/>
    <connection from="J1_J2" to="J1_J2.-60" fromLane="1" toLane="2" via=":J1_J2.-60_0_2" dir="s" state="M"/>
    <connection from="J1_J2.-60" to="J2_S2" fromLane="0" toLane="0" via=":J2_10_0" tl="J2" linkIndex="10" dir="r" state="O"/>
    <connection from="J1_J2.-60" to="J2_E" fromLane="0" toLane="0" via=":J2_11_0" tl="J2" linkIndex="11" dir="s" state="O"/>
    <connection from="J1_J2.-60" to="J2_E" fromLane="1" toLane="1" via=":J2_11_1" tl="J2" linkIndex="12" dir="s" state="O"/>
    <connection from="J1_J2.-60" to="J2_N2" fromLane="2" toLane="0" via=":J2_13_0" tl="J2" linkIndex="13" dir="l" state="o"/>
    <connection from="J2_J1" to="J2_J1.-60" fromLane="0" toLane="0" via=":J2_J1.-60_0_0" dir="s" state="M"/>
    <connection from="J2_J1" to="J2_J1.-60" fromLane="1" toLane="1" via=":J2_J1.-60_0_1" dir="s" state="M"/>
    <connection from="J2_J1" to="J2_J1.-60" fromLane="1" toLane="2" via=":J2_J1.-60_0_2" dir="s" state="M"/>
    <connection from="J2_J1.-60" to="J1_N1" fromLane="0" toLane="0" via=":J1_3_0" tl="J1" linkIndex="3" dir="r" state="O"/>
    <connection from="J2_J1.-60" to="J1_W" fromLane="0" toLane="0" via=":J1_4_0" tl="J1" linkIndex="4" dir="s" state="O"/>
    <connection from="J2_J1.-60" to="J1_W" fromLane="1" toLane="1" via=":J1_4_1" tl="J1" linkIndex="5" dir="s" state="O"/>
    <connection from="J2_J1.-60" to="J1_S1" fromLane="2" toLane="0" via=":J1_6_0" tl="J1" linkIndex="6" dir="l" state="o"/>
    <connection from="N1_J1" to="J1_W" fromLane="0" toLane="0" via=":J1_0_0" tl="J1" linkIndex="0" dir="r" state="o"/>
    <connection from="N1_J1" to="J1_S1" fromLane="0" toLane="0" via=":J1_1_0" tl="J1" linkIndex="1" dir="s" state="o"/>
    <connection from="N1_J1" to="J1_J2" fromLane="0" toLane="1" via=":J1_2_0" tl="J1" linkIndex="2" dir="l" state="o"/>
    <connection from="N2_J2" to="J2_J1" fromLane="0" toLane="0" via=":J2_0_0" tl="J2" linkIndex="0" dir="r" state="o"/>
    <connection from="N2_J2" to="J2_S2" fromLane="0" toLane="0" via=":J2_1_0" tl="J2" linkIndex="1" dir="s" state="o"/>
    <connection from="N2_J2" to="J2_E" fromLane="0" toLane="1" via=":J2_2_0" tl="J2" linkIndex="2" dir="l" state="o"/>
    <connection from="S1_J1" to="J1_J2" fromLane="0" toLane="0" via=":J1_7_0" tl="J1" linkIndex="7" dir="r" state="o"/>
    <connection from="S1_J1" to="J1_N1" fromLane="0" toLane="0" via=":J1_8_0" tl="J1" linkIndex="8" dir="s" state="o"/>
    <connection from="S1_J1" to="J1_W" fromLane="0" toLane="1" via=":J1_9_0" tl="J1" linkIndex="9" dir="l" state="o"/>
    <connection from="S2_J2" to="J2_E" fromLane="0" toLane="0" via=":J2_7_0" tl="J2" linkIndex="7" dir="r" state="o"/>
    <connection from="S2_J2" to="J2_N2" fromLane="0" toLane="0" via=":J2_8_0" tl="J2" linkIndex="8" dir="s" state="o"/>
    <connection from="S2_J2" to="J2_J1" fromLane="0" toLane="1" via=":J2_9_0" tl="J2" linkIndex="9" dir="l" state="o"/>
    <connection from="W_J1" to="W_J1.-60" fromLane="0" toLane="0" via=":W_J1.-60_0_0" dir="s" state="M"/>
    <connection from="W_J1" to="W_J1.-60" fromLane="1" toLane="1" via=":W_J1.-60_0_1" dir="s" state="M"/>
    <connection from="W_J1" to="W_J1.-60" fromLane="1" toLane="2" via=":W_J1.-60_0_2" dir="s" state="M"/>
    <connection from="W_J1.-60" to="J1_S1" fromLane="0" toLane="0" via=":J1_10_0" tl="J1" linkIndex="10" dir="r" state="O"/>
    <connection from="W_J1.-60" to="J1_J2" fromLane="0" toLane="0" via=":J1_11_0" tl="J1" linkIndex="11" dir="s" state="O"/>
    <connection from="W_J1.-60" to="J1_J2" fromLane="1" toLane="1" via=":J1_11_1" tl="J1" linkIndex="12" dir="s" state="O"/>
    <connection from="W_J1.-60" to="J1_N1" fromLane="2" toLane="0" via=":J1_13_0" tl="J1" linkIndex="13" dir="l" state="o"/>

    <connection from=":E_J2.-60_0" to="E_J2.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_J2.-60_0" to="E_J2.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E_J2.-60_0" to="E_J2.-60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J1_0" to="J1_W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_1" to="J1_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2" to="J1_J2" fromLane="0" toLane="1" via=":J1_14_0" dir="l" state="m"/>
    <connection from=":J1_14" to="J1_J2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_3" to="J1_N1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_4" to="J1_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_4" to="J1_W" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_6" to="J1_S1" fromLane="0" toLane="0" via=":J1_15_0" dir="l" state="m"/>
    <connection from=":J1_15" to="J1_S1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J1_7" to="J1_J2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_8" to="J1_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_9" to="J1_W" fromLane="0" toLane="1" via=":J1_16_0" dir="l" state="m"/>
    <connection from=":J1_16" to="J1_W" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J1_10" to="J1_S1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_11" to="J1_J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_11" to="J1_J2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_13" to="J1_N1" fromLane="0" toLane="0" via=":J1_17_0" dir="l" state="m"/>
    <connection from=":J1_17" to="J1_N1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J1_J2.-60_0" to="J1_J2.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_J2.-60_0" to="J1_J2.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_J2.-60_0" to="J1_J2.-60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J2_0" to="J2_J1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_1" to="J2_S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2" to="J2_E" fromLane="0" toLane="1" via=":J2_14_0" dir="l" state="m"/>
    <connection from=":J2_14" to="J2_E" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J2_3" to="J2_N2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_4" to="J2_J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4" to="J2_J1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_6" to="J2_S2" fromLane="0" toLane="0" via=":J2_15_0" dir="l" state="m"/>
    <connection from=":J2_15" to="J2_S2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J2_7" to="J2_E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_8" to="J2_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_9" to="J2_J1" fromLane="0" toLane="1" via=":J2_16_0" dir="l" state="m"/>
    <connection from=":J2_16" to="J2_J1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J2_10" to="J2_S2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_11" to="J2_E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_11" to="J2_E" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_13" to="J2_N2" fromLane="0" toLane="0" via=":J2_17_0" dir="l" state="m"/>
    <connection from=":J2_17" to="J2_N2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J2_J1.-60_0" to="J2_J1.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_J1.-60_0" to="J2_J1.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_J1.-60_0" to="J2_J1.-60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":W_J1.-60_0" to="W_J1.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_J1.-60_0" to="W_J1.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":W_J1.-60_0" to="W_J1.-60" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
