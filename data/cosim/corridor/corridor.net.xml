<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T16:54:10.400485+00:00 by Eclipse SUMO netconvert 1.28.0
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
        <internal-junctions.vehicle-width value="2.5"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" internalJunctionsVehicleWidth="2.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,400.00" convBoundary="0.00,0.00,4750.00,800.00" origBoundary="0.00,-400.00,4750.00,400.00" projParameter="!"/>

    <edge id=":E_J8.-60_0" function="internal">
        <lane id=":E_J8.-60_0_0" index="0" speed="20.00" length="8.27" shape="4364.00,408.00,11.71 4356.00,408.00,11.75"/>
        <lane id=":E_J8.-60_0_1" index="1" speed="20.00" length="8.27" shape="4364.00,404.80,11.71 4356.00,404.80,11.75"/>
        <lane id=":E_J8.-60_0_2" index="2" speed="20.00" length="8.27" shape="4364.00,404.80,11.71 4361.54,404.30,11.72 4360.00,403.20,11.73 4358.46,402.10,11.74 4356.00,401.60,11.75"/>
    </edge>
    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="7.33" length="11.73" shape="448.40,413.60,4.00 448.05,409.75,3.98 447.00,407.00,3.96 445.25,405.35,3.95 442.80,404.80,3.94"/>
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="13.89" length="27.20" shape="448.40,413.60,4.00 448.40,386.40,4.00"/>
    </edge>
    <edge id=":J1_2" function="internal">
        <lane id=":J1_2_0" index="0" speed="9.94" length="5.18" shape="448.40,413.60,4.00 448.75,408.43,4.02"/>
    </edge>
    <edge id=":J1_14" function="internal">
        <lane id=":J1_14_0" index="0" speed="9.94" length="17.30" shape="448.75,408.43,4.02 448.95,405.55,4.04 450.60,399.80,4.06 453.35,396.35,4.08 457.20,395.20,4.10"/>
    </edge>
    <edge id=":J1_3" function="internal">
        <lane id=":J1_3_0" index="0" speed="6.51" length="9.03" shape="457.20,408.00,4.10 454.75,408.35,4.07 453.00,409.40,4.05 451.95,411.15,4.03 451.60,413.60,4.00"/>
    </edge>
    <edge id=":J1_4" function="internal">
        <lane id=":J1_4_0" index="0" speed="20.00" length="14.86" shape="457.20,408.00,4.10 452.88,407.50,4.05 450.00,406.40,4.02 447.12,405.30,3.98 442.80,404.80,3.94"/>
        <lane id=":J1_4_1" index="1" speed="20.00" length="14.86" shape="457.20,404.80,4.10 452.88,404.30,4.05 450.00,403.20,4.02 447.12,402.10,3.98 442.80,401.60,3.94"/>
    </edge>
    <edge id=":J1_6" function="internal">
        <lane id=":J1_6_0" index="0" speed="9.32" length="7.28" shape="457.20,401.60,4.10 453.35,400.65,4.08 451.05,398.27,4.06"/>
    </edge>
    <edge id=":J1_15" function="internal">
        <lane id=":J1_15_0" index="0" speed="9.32" length="12.35" shape="451.05,398.27,4.06 450.60,397.80,4.06 448.95,393.05,4.04 448.40,386.40,4.00"/>
    </edge>
    <edge id=":J1_7" function="internal">
        <lane id=":J1_7_0" index="0" speed="6.51" length="9.03" shape="451.60,386.40,4.00 451.95,388.85,4.03 453.00,390.60,4.05 454.75,391.65,4.07 457.20,392.00,4.10"/>
    </edge>
    <edge id=":J1_8" function="internal">
        <lane id=":J1_8_0" index="0" speed="13.89" length="27.20" shape="451.60,386.40,4.00 451.60,413.60,4.00"/>
    </edge>
    <edge id=":J1_9" function="internal">
        <lane id=":J1_9_0" index="0" speed="9.32" length="4.30" shape="451.60,386.40,4.00 451.25,390.68,3.99"/>
    </edge>
    <edge id=":J1_16" function="internal">
        <lane id=":J1_16_0" index="0" speed="9.32" length="15.33" shape="451.25,390.68,3.99 451.05,393.05,3.98 449.40,397.80,3.96 446.65,400.65,3.95 442.80,401.60,3.94"/>
    </edge>
    <edge id=":J1_10" function="internal">
        <lane id=":J1_10_0" index="0" speed="6.51" length="9.03" shape="442.80,392.00,3.94 445.25,391.65,3.95 447.00,390.60,3.97 448.05,388.85,3.98 448.40,386.40,4.00"/>
    </edge>
    <edge id=":J1_11" function="internal">
        <lane id=":J1_11_0" index="0" speed="20.00" length="14.40" shape="442.80,392.00,3.94 457.20,392.00,4.10"/>
        <lane id=":J1_11_1" index="1" speed="20.00" length="14.40" shape="442.80,395.20,3.94 457.20,395.20,4.10"/>
    </edge>
    <edge id=":J1_13" function="internal">
        <lane id=":J1_13_0" index="0" speed="9.32" length="2.68" shape="442.80,398.40,3.94 445.40,399.04,3.95"/>
    </edge>
    <edge id=":J1_17" function="internal">
        <lane id=":J1_17_0" index="0" speed="9.32" length="16.95" shape="445.40,399.04,3.95 446.65,399.35,3.95 449.40,402.20,3.96 451.05,406.95,3.98 451.60,413.60,4.00"/>
    </edge>
    <edge id=":J1_J2.-60_0" function="internal">
        <lane id=":J1_J2.-60_0_0" index="0" speed="20.00" length="8.27" shape="806.01,392.00,9.08 814.01,392.00,9.20"/>
        <lane id=":J1_J2.-60_0_1" index="1" speed="20.00" length="8.27" shape="806.01,395.20,9.08 814.01,395.20,9.20"/>
        <lane id=":J1_J2.-60_0_2" index="2" speed="20.00" length="8.27" shape="806.01,395.20,9.08 808.47,395.70,9.12 810.01,396.80,9.14 811.55,397.90,9.16 814.01,398.40,9.20"/>
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" speed="6.51" length="9.03" shape="868.40,413.60,10.00 868.05,411.15,9.97 867.00,409.40,9.95 865.25,408.35,9.93 862.80,408.00,9.90"/>
    </edge>
    <edge id=":J2_1" function="internal">
        <lane id=":J2_1_0" index="0" speed="13.89" length="27.20" shape="868.40,413.60,10.00 868.40,386.40,10.00"/>
    </edge>
    <edge id=":J2_2" function="internal">
        <lane id=":J2_2_0" index="0" speed="9.71" length="5.18" shape="868.40,413.60,10.00 869.08,408.47,10.00"/>
    </edge>
    <edge id=":J2_14" function="internal">
        <lane id=":J2_14_0" index="0" speed="9.71" length="16.21" shape="869.08,408.47,10.00 869.16,407.86,9.99 871.15,401.85,9.99 873.97,397.12,9.98 877.20,395.20,9.98"/>
    </edge>
    <edge id=":J2_3" function="internal">
        <lane id=":J2_3_0" index="0" speed="6.51" length="9.03" shape="877.20,408.00,9.98 874.75,408.35,9.99 873.00,409.40,9.99 871.95,411.15,9.99 871.60,413.60,10.00"/>
    </edge>
    <edge id=":J2_4" function="internal">
        <lane id=":J2_4_0" index="0" speed="20.00" length="14.40" shape="877.20,408.00,9.98 862.80,408.00,9.90"/>
        <lane id=":J2_4_1" index="1" speed="20.00" length="14.40" shape="877.20,404.80,9.98 862.80,404.80,9.90"/>
    </edge>
    <edge id=":J2_6" function="internal">
        <lane id=":J2_6_0" index="0" speed="9.32" length="7.28" shape="877.20,401.60,9.98 873.35,400.65,9.98 871.05,398.27,9.99"/>
    </edge>
    <edge id=":J2_15" function="internal">
        <lane id=":J2_15_0" index="0" speed="9.32" length="12.35" shape="871.05,398.27,9.99 870.60,397.80,9.99 868.95,393.05,9.99 868.40,386.40,10.00"/>
    </edge>
    <edge id=":J2_7" function="internal">
        <lane id=":J2_7_0" index="0" speed="6.51" length="9.03" shape="871.60,386.40,10.00 871.95,388.85,9.99 873.00,390.60,9.99 874.75,391.65,9.99 877.20,392.00,9.98"/>
    </edge>
    <edge id=":J2_8" function="internal">
        <lane id=":J2_8_0" index="0" speed="13.89" length="27.20" shape="871.60,386.40,10.00 871.60,413.60,10.00"/>
    </edge>
    <edge id=":J2_9" function="internal">
        <lane id=":J2_9_0" index="0" speed="9.71" length="5.18" shape="871.60,386.40,10.00 870.92,391.53,9.98"/>
    </edge>
    <edge id=":J2_16" function="internal">
        <lane id=":J2_16_0" index="0" speed="9.71" length="16.21" shape="870.92,391.53,9.98 870.84,392.14,9.97 868.85,398.15,9.94 866.03,402.88,9.92 862.80,404.80,9.90"/>
    </edge>
    <edge id=":J2_10" function="internal">
        <lane id=":J2_10_0" index="0" speed="6.51" length="9.03" shape="862.80,392.00,9.90 865.25,391.65,9.93 867.00,390.60,9.95 868.05,388.85,9.97 868.40,386.40,10.00"/>
    </edge>
    <edge id=":J2_11" function="internal">
        <lane id=":J2_11_0" index="0" speed="20.00" length="14.40" shape="862.80,392.00,9.90 877.20,392.00,9.98"/>
        <lane id=":J2_11_1" index="1" speed="20.00" length="14.40" shape="862.80,395.20,9.90 877.20,395.20,9.98"/>
    </edge>
    <edge id=":J2_13" function="internal">
        <lane id=":J2_13_0" index="0" speed="9.32" length="7.28" shape="862.80,398.40,9.90 866.65,399.35,9.92 868.95,401.73,9.94"/>
    </edge>
    <edge id=":J2_17" function="internal">
        <lane id=":J2_17_0" index="0" speed="9.32" length="12.35" shape="868.95,401.73,9.94 869.40,402.20,9.94 871.05,406.95,9.96 871.60,413.60,10.00"/>
    </edge>
    <edge id=":J2_J1.-60_0" function="internal">
        <lane id=":J2_J1.-60_0_0" index="0" speed="20.00" length="8.27" shape="513.99,408.00,4.92 505.99,408.00,4.80"/>
        <lane id=":J2_J1.-60_0_1" index="1" speed="20.00" length="8.27" shape="513.99,404.80,4.92 505.99,404.80,4.80"/>
        <lane id=":J2_J1.-60_0_2" index="2" speed="20.00" length="8.27" shape="513.99,404.80,4.92 511.53,404.30,4.88 509.99,403.20,4.86 508.45,402.10,4.84 505.99,401.60,4.80"/>
    </edge>
    <edge id=":J2_J3.-60_0" function="internal">
        <lane id=":J2_J3.-60_0_0" index="0" speed="20.00" length="8.27" shape="1556.00,392.00,8.17 1564.00,392.00,8.15"/>
        <lane id=":J2_J3.-60_0_1" index="1" speed="20.00" length="8.27" shape="1556.00,395.20,8.17 1564.00,395.20,8.15"/>
        <lane id=":J2_J3.-60_0_2" index="2" speed="20.00" length="8.27" shape="1556.00,395.20,8.17 1558.46,395.70,8.16 1560.00,396.80,8.16 1561.54,397.90,8.16 1564.00,398.40,8.15"/>
    </edge>
    <edge id=":J3_0" function="internal">
        <lane id=":J3_0_0" index="0" speed="6.51" length="9.03" shape="1618.40,413.60,8.00 1618.05,411.15,8.01 1617.00,409.40,8.01 1615.25,408.35,8.01 1612.80,408.00,8.02"/>
    </edge>
    <edge id=":J3_1" function="internal">
        <lane id=":J3_1_0" index="0" speed="13.89" length="27.20" shape="1618.40,413.60,8.00 1618.40,386.40,8.00"/>
    </edge>
    <edge id=":J3_2" function="internal">
        <lane id=":J3_2_0" index="0" speed="9.71" length="5.18" shape="1618.40,413.60,8.00 1619.08,408.47,8.03"/>
    </edge>
    <edge id=":J3_14" function="internal">
        <lane id=":J3_14_0" index="0" speed="9.71" length="16.21" shape="1619.08,408.47,8.03 1619.16,407.86,8.03 1621.15,401.85,8.06 1623.97,397.12,8.09 1627.20,395.20,8.11"/>
    </edge>
    <edge id=":J3_3" function="internal">
        <lane id=":J3_3_0" index="0" speed="6.51" length="9.03" shape="1627.20,408.00,8.11 1624.75,408.35,8.08 1623.00,409.40,8.06 1621.95,411.15,8.03 1621.60,413.60,8.00"/>
    </edge>
    <edge id=":J3_4" function="internal">
        <lane id=":J3_4_0" index="0" speed="20.00" length="14.40" shape="1627.20,408.00,8.11 1612.80,408.00,8.02"/>
        <lane id=":J3_4_1" index="1" speed="20.00" length="14.40" shape="1627.20,404.80,8.11 1612.80,404.80,8.02"/>
    </edge>
    <edge id=":J3_6" function="internal">
        <lane id=":J3_6_0" index="0" speed="9.32" length="7.28" shape="1627.20,401.60,8.11 1623.35,400.65,8.09 1621.05,398.27,8.07"/>
    </edge>
    <edge id=":J3_15" function="internal">
        <lane id=":J3_15_0" index="0" speed="9.32" length="12.35" shape="1621.05,398.27,8.07 1620.60,397.80,8.07 1618.95,393.05,8.04 1618.40,386.40,8.00"/>
    </edge>
    <edge id=":J3_7" function="internal">
        <lane id=":J3_7_0" index="0" speed="6.51" length="9.03" shape="1621.60,386.40,8.00 1621.95,388.85,8.03 1623.00,390.60,8.06 1624.75,391.65,8.08 1627.20,392.00,8.11"/>
    </edge>
    <edge id=":J3_8" function="internal">
        <lane id=":J3_8_0" index="0" speed="13.89" length="27.20" shape="1621.60,386.40,8.00 1621.60,413.60,8.00"/>
    </edge>
    <edge id=":J3_9" function="internal">
        <lane id=":J3_9_0" index="0" speed="9.71" length="5.18" shape="1621.60,386.40,8.00 1620.92,391.53,8.00"/>
    </edge>
    <edge id=":J3_16" function="internal">
        <lane id=":J3_16_0" index="0" speed="9.71" length="16.21" shape="1620.92,391.53,8.00 1620.84,392.14,8.01 1618.85,398.15,8.01 1616.03,402.88,8.02 1612.80,404.80,8.02"/>
    </edge>
    <edge id=":J3_10" function="internal">
        <lane id=":J3_10_0" index="0" speed="6.51" length="9.03" shape="1612.80,392.00,8.02 1615.25,391.65,8.01 1617.00,390.60,8.01 1618.05,388.85,8.01 1618.40,386.40,8.00"/>
    </edge>
    <edge id=":J3_11" function="internal">
        <lane id=":J3_11_0" index="0" speed="20.00" length="14.40" shape="1612.80,392.00,8.02 1627.20,392.00,8.11"/>
        <lane id=":J3_11_1" index="1" speed="20.00" length="14.40" shape="1612.80,395.20,8.02 1627.20,395.20,8.11"/>
    </edge>
    <edge id=":J3_13" function="internal">
        <lane id=":J3_13_0" index="0" speed="9.32" length="7.28" shape="1612.80,398.40,8.02 1616.65,399.35,8.02 1618.95,401.73,8.01"/>
    </edge>
    <edge id=":J3_17" function="internal">
        <lane id=":J3_17_0" index="0" speed="9.32" length="12.35" shape="1618.95,401.73,8.01 1619.40,402.20,8.01 1621.05,406.95,8.01 1621.60,413.60,8.00"/>
    </edge>
    <edge id=":J3_J2.-60_0" function="internal">
        <lane id=":J3_J2.-60_0_0" index="0" speed="20.00" length="8.27" shape="934.00,408.00,9.83 926.00,408.00,9.85"/>
        <lane id=":J3_J2.-60_0_1" index="1" speed="20.00" length="8.27" shape="934.00,404.80,9.83 926.00,404.80,9.85"/>
        <lane id=":J3_J2.-60_0_2" index="2" speed="20.00" length="8.27" shape="934.00,404.80,9.83 931.54,404.30,9.84 930.00,403.20,9.84 928.46,402.10,9.84 926.00,401.60,9.85"/>
    </edge>
    <edge id=":J3_J4.-60_0" function="internal">
        <lane id=":J3_J4.-60_0_0" index="0" speed="20.00" length="8.27" shape="1946.01,392.00,13.02 1954.01,392.00,13.14"/>
        <lane id=":J3_J4.-60_0_1" index="1" speed="20.00" length="8.27" shape="1946.01,395.20,13.02 1954.01,395.20,13.14"/>
        <lane id=":J3_J4.-60_0_2" index="2" speed="20.00" length="8.27" shape="1946.01,395.20,13.02 1948.47,395.70,13.05 1950.01,396.80,13.08 1951.55,397.90,13.11 1954.01,398.40,13.14"/>
    </edge>
    <edge id=":J4_0" function="internal">
        <lane id=":J4_0_0" index="0" speed="6.51" length="9.03" shape="2008.40,413.60,14.00 2008.05,411.15,13.97 2007.00,409.40,13.94 2005.25,408.35,13.92 2002.80,408.00,13.89"/>
    </edge>
    <edge id=":J4_1" function="internal">
        <lane id=":J4_1_0" index="0" speed="13.89" length="27.20" shape="2008.40,413.60,14.00 2008.40,386.40,14.00"/>
    </edge>
    <edge id=":J4_2" function="internal">
        <lane id=":J4_2_0" index="0" speed="9.71" length="5.18" shape="2008.40,413.60,14.00 2009.08,408.47,13.98"/>
    </edge>
    <edge id=":J4_14" function="internal">
        <lane id=":J4_14_0" index="0" speed="9.71" length="16.21" shape="2009.08,408.47,13.98 2009.16,407.86,13.98 2011.15,401.85,13.95 2013.97,397.12,13.92 2017.20,395.20,13.91"/>
    </edge>
    <edge id=":J4_3" function="internal">
        <lane id=":J4_3_0" index="0" speed="6.51" length="9.03" shape="2017.20,408.00,13.91 2014.75,408.35,13.93 2013.00,409.40,13.95 2011.95,411.15,13.98 2011.60,413.60,14.00"/>
    </edge>
    <edge id=":J4_4" function="internal">
        <lane id=":J4_4_0" index="0" speed="20.00" length="14.40" shape="2017.20,408.00,13.91 2002.80,408.00,13.89"/>
        <lane id=":J4_4_1" index="1" speed="20.00" length="14.40" shape="2017.20,404.80,13.91 2002.80,404.80,13.89"/>
    </edge>
    <edge id=":J4_6" function="internal">
        <lane id=":J4_6_0" index="0" speed="9.32" length="7.28" shape="2017.20,401.60,13.91 2013.35,400.65,13.93 2011.05,398.27,13.94"/>
    </edge>
    <edge id=":J4_15" function="internal">
        <lane id=":J4_15_0" index="0" speed="9.32" length="12.35" shape="2011.05,398.27,13.94 2010.60,397.80,13.95 2008.95,393.05,13.97 2008.40,386.40,14.00"/>
    </edge>
    <edge id=":J4_7" function="internal">
        <lane id=":J4_7_0" index="0" speed="6.51" length="9.03" shape="2011.60,386.40,14.00 2011.95,388.85,13.97 2013.00,390.60,13.95 2014.75,391.65,13.93 2017.20,392.00,13.91"/>
    </edge>
    <edge id=":J4_8" function="internal">
        <lane id=":J4_8_0" index="0" speed="13.89" length="27.20" shape="2011.60,386.40,14.00 2011.60,413.60,14.00"/>
    </edge>
    <edge id=":J4_9" function="internal">
        <lane id=":J4_9_0" index="0" speed="9.71" length="5.18" shape="2011.60,386.40,14.00 2010.92,391.53,13.97"/>
    </edge>
    <edge id=":J4_16" function="internal">
        <lane id=":J4_16_0" index="0" speed="9.71" length="16.21" shape="2010.92,391.53,13.97 2010.84,392.14,13.97 2008.85,398.15,13.94 2006.03,402.88,13.91 2002.80,404.80,13.89"/>
    </edge>
    <edge id=":J4_10" function="internal">
        <lane id=":J4_10_0" index="0" speed="6.51" length="9.03" shape="2002.80,392.00,13.89 2005.25,391.65,13.92 2007.00,390.60,13.94 2008.05,388.85,13.97 2008.40,386.40,14.00"/>
    </edge>
    <edge id=":J4_11" function="internal">
        <lane id=":J4_11_0" index="0" speed="20.00" length="14.40" shape="2002.80,392.00,13.89 2017.20,392.00,13.91"/>
        <lane id=":J4_11_1" index="1" speed="20.00" length="14.40" shape="2002.80,395.20,13.89 2017.20,395.20,13.91"/>
    </edge>
    <edge id=":J4_13" function="internal">
        <lane id=":J4_13_0" index="0" speed="9.32" length="7.28" shape="2002.80,398.40,13.89 2006.65,399.35,13.91 2008.95,401.73,13.93"/>
    </edge>
    <edge id=":J4_17" function="internal">
        <lane id=":J4_17_0" index="0" speed="9.32" length="12.35" shape="2008.95,401.73,13.93 2009.40,402.20,13.93 2011.05,406.95,13.96 2011.60,413.60,14.00"/>
    </edge>
    <edge id=":J4_J3.-60_0" function="internal">
        <lane id=":J4_J3.-60_0_0" index="0" speed="20.00" length="8.27" shape="1683.99,408.00,8.98 1675.99,408.00,8.86"/>
        <lane id=":J4_J3.-60_0_1" index="1" speed="20.00" length="8.27" shape="1683.99,404.80,8.98 1675.99,404.80,8.86"/>
        <lane id=":J4_J3.-60_0_2" index="2" speed="20.00" length="8.27" shape="1683.99,404.80,8.98 1681.53,404.30,8.95 1679.99,403.20,8.92 1678.45,402.10,8.89 1675.99,401.60,8.86"/>
    </edge>
    <edge id=":J4_J5.-60_0" function="internal">
        <lane id=":J4_J5.-60_0_0" index="0" speed="20.00" length="8.27" shape="2576.00,392.00,6.81 2584.00,392.00,6.71"/>
        <lane id=":J4_J5.-60_0_1" index="1" speed="20.00" length="8.27" shape="2576.00,395.20,6.81 2584.00,395.20,6.71"/>
        <lane id=":J4_J5.-60_0_2" index="2" speed="20.00" length="8.27" shape="2576.00,395.20,6.81 2578.46,395.70,6.78 2580.00,396.80,6.76 2581.54,397.90,6.74 2584.00,398.40,6.71"/>
    </edge>
    <edge id=":J5_0" function="internal">
        <lane id=":J5_0_0" index="0" speed="6.51" length="9.03" shape="2638.40,413.60,6.00 2638.05,411.15,6.03 2637.00,409.40,6.05 2635.25,408.35,6.07 2632.80,408.00,6.09"/>
    </edge>
    <edge id=":J5_1" function="internal">
        <lane id=":J5_1_0" index="0" speed="13.89" length="27.20" shape="2638.40,413.60,6.00 2638.40,386.40,6.00"/>
    </edge>
    <edge id=":J5_2" function="internal">
        <lane id=":J5_2_0" index="0" speed="9.71" length="5.18" shape="2638.40,413.60,6.00 2639.08,408.47,5.98"/>
    </edge>
    <edge id=":J5_14" function="internal">
        <lane id=":J5_14_0" index="0" speed="9.71" length="16.21" shape="2639.08,408.47,5.98 2639.16,407.86,5.98 2641.15,401.85,5.96 2643.97,397.12,5.94 2647.20,395.20,5.93"/>
    </edge>
    <edge id=":J5_3" function="internal">
        <lane id=":J5_3_0" index="0" speed="6.51" length="9.03" shape="2647.20,408.00,5.93 2644.75,408.35,5.95 2643.00,409.40,5.97 2641.95,411.15,5.98 2641.60,413.60,6.00"/>
    </edge>
    <edge id=":J5_4" function="internal">
        <lane id=":J5_4_0" index="0" speed="20.00" length="14.40" shape="2647.20,408.00,5.93 2632.80,408.00,6.09"/>
        <lane id=":J5_4_1" index="1" speed="20.00" length="14.40" shape="2647.20,404.80,5.93 2632.80,404.80,6.09"/>
    </edge>
    <edge id=":J5_6" function="internal">
        <lane id=":J5_6_0" index="0" speed="9.32" length="7.28" shape="2647.20,401.60,5.93 2643.35,400.65,5.95 2641.05,398.27,5.96"/>
    </edge>
    <edge id=":J5_15" function="internal">
        <lane id=":J5_15_0" index="0" speed="9.32" length="12.35" shape="2641.05,398.27,5.96 2640.60,397.80,5.96 2638.95,393.05,5.98 2638.40,386.40,6.00"/>
    </edge>
    <edge id=":J5_7" function="internal">
        <lane id=":J5_7_0" index="0" speed="6.51" length="9.03" shape="2641.60,386.40,6.00 2641.95,388.85,5.98 2643.00,390.60,5.97 2644.75,391.65,5.95 2647.20,392.00,5.93"/>
    </edge>
    <edge id=":J5_8" function="internal">
        <lane id=":J5_8_0" index="0" speed="13.89" length="27.20" shape="2641.60,386.40,6.00 2641.60,413.60,6.00"/>
    </edge>
    <edge id=":J5_9" function="internal">
        <lane id=":J5_9_0" index="0" speed="9.71" length="5.18" shape="2641.60,386.40,6.00 2640.92,391.53,6.02"/>
    </edge>
    <edge id=":J5_16" function="internal">
        <lane id=":J5_16_0" index="0" speed="9.71" length="16.21" shape="2640.92,391.53,6.02 2640.84,392.14,6.02 2638.85,398.15,6.05 2636.03,402.88,6.08 2632.80,404.80,6.09"/>
    </edge>
    <edge id=":J5_10" function="internal">
        <lane id=":J5_10_0" index="0" speed="6.51" length="9.03" shape="2632.80,392.00,6.09 2635.25,391.65,6.07 2637.00,390.60,6.05 2638.05,388.85,6.02 2638.40,386.40,6.00"/>
    </edge>
    <edge id=":J5_11" function="internal">
        <lane id=":J5_11_0" index="0" speed="20.00" length="14.40" shape="2632.80,392.00,6.09 2647.20,392.00,5.93"/>
        <lane id=":J5_11_1" index="1" speed="20.00" length="14.40" shape="2632.80,395.20,6.09 2647.20,395.20,5.93"/>
    </edge>
    <edge id=":J5_13" function="internal">
        <lane id=":J5_13_0" index="0" speed="9.32" length="7.28" shape="2632.80,398.40,6.09 2636.65,399.35,6.07 2638.95,401.73,6.06"/>
    </edge>
    <edge id=":J5_17" function="internal">
        <lane id=":J5_17_0" index="0" speed="9.32" length="12.35" shape="2638.95,401.73,6.06 2639.40,402.20,6.05 2641.05,406.95,6.03 2641.60,413.60,6.00"/>
    </edge>
    <edge id=":J5_J4.-60_0" function="internal">
        <lane id=":J5_J4.-60_0_0" index="0" speed="20.00" length="8.27" shape="2074.00,408.00,13.19 2066.00,408.00,13.29"/>
        <lane id=":J5_J4.-60_0_1" index="1" speed="20.00" length="8.27" shape="2074.00,404.80,13.19 2066.00,404.80,13.29"/>
        <lane id=":J5_J4.-60_0_2" index="2" speed="20.00" length="8.27" shape="2074.00,404.80,13.19 2071.54,404.30,13.22 2070.00,403.20,13.24 2068.46,402.10,13.26 2066.00,401.60,13.29"/>
    </edge>
    <edge id=":J5_J6.-60_0" function="internal">
        <lane id=":J5_J6.-60_0_0" index="0" speed="20.00" length="8.27" shape="2996.00,392.00,2.61 3004.00,392.00,2.53"/>
        <lane id=":J5_J6.-60_0_1" index="1" speed="20.00" length="8.27" shape="2996.00,395.20,2.61 3004.00,395.20,2.53"/>
        <lane id=":J5_J6.-60_0_2" index="2" speed="20.00" length="8.27" shape="2996.00,395.20,2.61 2998.46,395.70,2.59 3000.00,396.80,2.57 3001.54,397.90,2.55 3004.00,398.40,2.53"/>
    </edge>
    <edge id=":J6_0" function="internal">
        <lane id=":J6_0_0" index="0" speed="6.51" length="9.03" shape="3058.40,413.60,2.00 3058.05,411.15,2.02 3057.00,409.40,2.03 3055.25,408.35,2.05 3052.80,408.00,2.07"/>
    </edge>
    <edge id=":J6_1" function="internal">
        <lane id=":J6_1_0" index="0" speed="13.89" length="27.20" shape="3058.40,413.60,2.00 3058.40,386.40,2.00"/>
    </edge>
    <edge id=":J6_2" function="internal">
        <lane id=":J6_2_0" index="0" speed="9.71" length="5.18" shape="3058.40,413.60,2.00 3059.08,408.47,2.02"/>
    </edge>
    <edge id=":J6_14" function="internal">
        <lane id=":J6_14_0" index="0" speed="9.71" length="16.21" shape="3059.08,408.47,2.02 3059.16,407.86,2.02 3061.15,401.85,2.04 3063.97,397.12,2.06 3067.20,395.20,2.07"/>
    </edge>
    <edge id=":J6_3" function="internal">
        <lane id=":J6_3_0" index="0" speed="6.51" length="9.03" shape="3067.20,408.00,2.07 3064.75,408.35,2.05 3063.00,409.40,2.03 3061.95,411.15,2.02 3061.60,413.60,2.00"/>
    </edge>
    <edge id=":J6_4" function="internal">
        <lane id=":J6_4_0" index="0" speed="20.00" length="14.40" shape="3067.20,408.00,2.07 3052.80,408.00,2.07"/>
        <lane id=":J6_4_1" index="1" speed="20.00" length="14.40" shape="3067.20,404.80,2.07 3052.80,404.80,2.07"/>
    </edge>
    <edge id=":J6_6" function="internal">
        <lane id=":J6_6_0" index="0" speed="9.32" length="7.28" shape="3067.20,401.60,2.07 3063.35,400.65,2.05 3061.05,398.27,2.04"/>
    </edge>
    <edge id=":J6_15" function="internal">
        <lane id=":J6_15_0" index="0" speed="9.32" length="12.35" shape="3061.05,398.27,2.04 3060.60,397.80,2.04 3058.95,393.05,2.02 3058.40,386.40,2.00"/>
    </edge>
    <edge id=":J6_7" function="internal">
        <lane id=":J6_7_0" index="0" speed="6.51" length="9.03" shape="3061.60,386.40,2.00 3061.95,388.85,2.02 3063.00,390.60,2.03 3064.75,391.65,2.05 3067.20,392.00,2.07"/>
    </edge>
    <edge id=":J6_8" function="internal">
        <lane id=":J6_8_0" index="0" speed="13.89" length="27.20" shape="3061.60,386.40,2.00 3061.60,413.60,2.00"/>
    </edge>
    <edge id=":J6_9" function="internal">
        <lane id=":J6_9_0" index="0" speed="9.71" length="5.18" shape="3061.60,386.40,2.00 3060.92,391.53,2.02"/>
    </edge>
    <edge id=":J6_16" function="internal">
        <lane id=":J6_16_0" index="0" speed="9.71" length="16.21" shape="3060.92,391.53,2.02 3060.84,392.14,2.02 3058.85,398.15,2.04 3056.03,402.88,2.06 3052.80,404.80,2.07"/>
    </edge>
    <edge id=":J6_10" function="internal">
        <lane id=":J6_10_0" index="0" speed="6.51" length="9.03" shape="3052.80,392.00,2.07 3055.25,391.65,2.05 3057.00,390.60,2.03 3058.05,388.85,2.02 3058.40,386.40,2.00"/>
    </edge>
    <edge id=":J6_11" function="internal">
        <lane id=":J6_11_0" index="0" speed="20.00" length="14.40" shape="3052.80,392.00,2.07 3067.20,392.00,2.07"/>
        <lane id=":J6_11_1" index="1" speed="20.00" length="14.40" shape="3052.80,395.20,2.07 3067.20,395.20,2.07"/>
    </edge>
    <edge id=":J6_13" function="internal">
        <lane id=":J6_13_0" index="0" speed="9.32" length="7.28" shape="3052.80,398.40,2.07 3056.65,399.35,2.05 3058.95,401.73,2.04"/>
    </edge>
    <edge id=":J6_17" function="internal">
        <lane id=":J6_17_0" index="0" speed="9.32" length="12.35" shape="3058.95,401.73,2.04 3059.40,402.20,2.04 3061.05,406.95,2.02 3061.60,413.60,2.00"/>
    </edge>
    <edge id=":J6_J5.-60_0" function="internal">
        <lane id=":J6_J5.-60_0_0" index="0" speed="20.00" length="8.27" shape="2704.00,408.00,5.39 2696.00,408.00,5.47"/>
        <lane id=":J6_J5.-60_0_1" index="1" speed="20.00" length="8.27" shape="2704.00,404.80,5.39 2696.00,404.80,5.47"/>
        <lane id=":J6_J5.-60_0_2" index="2" speed="20.00" length="8.27" shape="2704.00,404.80,5.39 2701.54,404.30,5.41 2700.00,403.20,5.43 2698.46,402.10,5.45 2696.00,401.60,5.47"/>
    </edge>
    <edge id=":J6_J7.-60_0" function="internal">
        <lane id=":J6_J7.-60_0_0" index="0" speed="20.00" length="8.27" shape="3746.00,392.00,8.40 3754.00,392.00,8.48"/>
        <lane id=":J6_J7.-60_0_1" index="1" speed="20.00" length="8.27" shape="3746.00,395.20,8.40 3754.00,395.20,8.48"/>
        <lane id=":J6_J7.-60_0_2" index="2" speed="20.00" length="8.27" shape="3746.00,395.20,8.40 3748.46,395.70,8.42 3750.00,396.80,8.44 3751.54,397.90,8.46 3754.00,398.40,8.48"/>
    </edge>
    <edge id=":J7_0" function="internal">
        <lane id=":J7_0_0" index="0" speed="6.51" length="9.03" shape="3808.40,413.60,9.00 3808.05,411.15,8.98 3807.00,409.40,8.97 3805.25,408.35,8.95 3802.80,408.00,8.93"/>
    </edge>
    <edge id=":J7_1" function="internal">
        <lane id=":J7_1_0" index="0" speed="13.89" length="27.20" shape="3808.40,413.60,9.00 3808.40,386.40,9.00"/>
    </edge>
    <edge id=":J7_2" function="internal">
        <lane id=":J7_2_0" index="0" speed="9.71" length="5.18" shape="3808.40,413.60,9.00 3809.08,408.47,9.01"/>
    </edge>
    <edge id=":J7_14" function="internal">
        <lane id=":J7_14_0" index="0" speed="9.71" length="16.21" shape="3809.08,408.47,9.01 3809.16,407.86,9.01 3811.15,401.85,9.02 3813.97,397.12,9.04 3817.20,395.20,9.04"/>
    </edge>
    <edge id=":J7_3" function="internal">
        <lane id=":J7_3_0" index="0" speed="6.51" length="9.03" shape="3817.20,408.00,9.04 3814.75,408.35,9.03 3813.00,409.40,9.02 3811.95,411.15,9.01 3811.60,413.60,9.00"/>
    </edge>
    <edge id=":J7_4" function="internal">
        <lane id=":J7_4_0" index="0" speed="20.00" length="14.40" shape="3817.20,408.00,9.04 3802.80,408.00,8.93"/>
        <lane id=":J7_4_1" index="1" speed="20.00" length="14.40" shape="3817.20,404.80,9.04 3802.80,404.80,8.93"/>
    </edge>
    <edge id=":J7_6" function="internal">
        <lane id=":J7_6_0" index="0" speed="9.32" length="7.28" shape="3817.20,401.60,9.04 3813.35,400.65,9.04 3811.05,398.27,9.03"/>
    </edge>
    <edge id=":J7_15" function="internal">
        <lane id=":J7_15_0" index="0" speed="9.32" length="12.35" shape="3811.05,398.27,9.03 3810.60,397.80,9.03 3808.95,393.05,9.02 3808.40,386.40,9.00"/>
    </edge>
    <edge id=":J7_7" function="internal">
        <lane id=":J7_7_0" index="0" speed="6.51" length="9.03" shape="3811.60,386.40,9.00 3811.95,388.85,9.01 3813.00,390.60,9.02 3814.75,391.65,9.03 3817.20,392.00,9.04"/>
    </edge>
    <edge id=":J7_8" function="internal">
        <lane id=":J7_8_0" index="0" speed="13.89" length="27.20" shape="3811.60,386.40,9.00 3811.60,413.60,9.00"/>
    </edge>
    <edge id=":J7_9" function="internal">
        <lane id=":J7_9_0" index="0" speed="9.71" length="5.18" shape="3811.60,386.40,9.00 3810.92,391.53,8.98"/>
    </edge>
    <edge id=":J7_16" function="internal">
        <lane id=":J7_16_0" index="0" speed="9.71" length="16.21" shape="3810.92,391.53,8.98 3810.84,392.14,8.98 3808.85,398.15,8.96 3806.03,402.88,8.94 3802.80,404.80,8.93"/>
    </edge>
    <edge id=":J7_10" function="internal">
        <lane id=":J7_10_0" index="0" speed="6.51" length="9.03" shape="3802.80,392.00,8.93 3805.25,391.65,8.95 3807.00,390.60,8.97 3808.05,388.85,8.98 3808.40,386.40,9.00"/>
    </edge>
    <edge id=":J7_11" function="internal">
        <lane id=":J7_11_0" index="0" speed="20.00" length="14.40" shape="3802.80,392.00,8.93 3817.20,392.00,9.04"/>
        <lane id=":J7_11_1" index="1" speed="20.00" length="14.40" shape="3802.80,395.20,8.93 3817.20,395.20,9.04"/>
    </edge>
    <edge id=":J7_13" function="internal">
        <lane id=":J7_13_0" index="0" speed="9.32" length="7.28" shape="3802.80,398.40,8.93 3806.65,399.35,8.95 3808.95,401.73,8.96"/>
    </edge>
    <edge id=":J7_17" function="internal">
        <lane id=":J7_17_0" index="0" speed="9.32" length="12.35" shape="3808.95,401.73,8.96 3809.40,402.20,8.96 3811.05,406.95,8.98 3811.60,413.60,9.00"/>
    </edge>
    <edge id=":J7_J6.-60_0" function="internal">
        <lane id=":J7_J6.-60_0_0" index="0" speed="20.00" length="8.27" shape="3124.00,408.00,2.60 3116.00,408.00,2.52"/>
        <lane id=":J7_J6.-60_0_1" index="1" speed="20.00" length="8.27" shape="3124.00,404.80,2.60 3116.00,404.80,2.52"/>
        <lane id=":J7_J6.-60_0_2" index="2" speed="20.00" length="8.27" shape="3124.00,404.80,2.60 3121.54,404.30,2.58 3120.00,403.20,2.56 3118.46,402.10,2.54 3116.00,401.60,2.52"/>
    </edge>
    <edge id=":J7_J8.-60_0" function="internal">
        <lane id=":J7_J8.-60_0_0" index="0" speed="20.00" length="8.27" shape="4236.00,392.00,11.61 4244.00,392.00,11.65"/>
        <lane id=":J7_J8.-60_0_1" index="1" speed="20.00" length="8.27" shape="4236.00,395.20,11.61 4244.00,395.20,11.65"/>
        <lane id=":J7_J8.-60_0_2" index="2" speed="20.00" length="8.27" shape="4236.00,395.20,11.61 4238.46,395.70,11.62 4240.00,396.80,11.63 4241.54,397.90,11.64 4244.00,398.40,11.65"/>
    </edge>
    <edge id=":J8_0" function="internal">
        <lane id=":J8_0_0" index="0" speed="6.51" length="9.03" shape="4298.40,413.60,12.00 4298.05,411.15,11.99 4297.00,409.40,11.98 4295.25,408.35,11.97 4292.80,408.00,11.96"/>
    </edge>
    <edge id=":J8_1" function="internal">
        <lane id=":J8_1_0" index="0" speed="13.89" length="27.20" shape="4298.40,413.60,12.00 4298.40,386.40,12.00"/>
    </edge>
    <edge id=":J8_2" function="internal">
        <lane id=":J8_2_0" index="0" speed="9.32" length="4.30" shape="4298.40,413.60,12.00 4298.75,409.32,11.99"/>
    </edge>
    <edge id=":J8_14" function="internal">
        <lane id=":J8_14_0" index="0" speed="9.32" length="15.33" shape="4298.75,409.32,11.99 4298.95,406.95,11.99 4300.60,402.20,11.98 4303.35,399.35,11.97 4307.20,398.40,11.97"/>
    </edge>
    <edge id=":J8_3" function="internal">
        <lane id=":J8_3_0" index="0" speed="6.51" length="9.03" shape="4307.20,408.00,11.97 4304.75,408.35,11.98 4303.00,409.40,11.98 4301.95,411.15,11.99 4301.60,413.60,12.00"/>
    </edge>
    <edge id=":J8_4" function="internal">
        <lane id=":J8_4_0" index="0" speed="20.00" length="14.40" shape="4307.20,408.00,11.97 4292.80,408.00,11.96"/>
        <lane id=":J8_4_1" index="1" speed="20.00" length="14.40" shape="4307.20,404.80,11.97 4292.80,404.80,11.96"/>
    </edge>
    <edge id=":J8_6" function="internal">
        <lane id=":J8_6_0" index="0" speed="9.32" length="2.68" shape="4307.20,401.60,11.97 4304.60,400.96,11.97"/>
    </edge>
    <edge id=":J8_15" function="internal">
        <lane id=":J8_15_0" index="0" speed="9.32" length="16.95" shape="4304.60,400.96,11.97 4303.35,400.65,11.97 4300.60,397.80,11.98 4298.95,393.05,11.99 4298.40,386.40,12.00"/>
    </edge>
    <edge id=":J8_7" function="internal">
        <lane id=":J8_7_0" index="0" speed="7.33" length="11.73" shape="4301.60,386.40,12.00 4301.95,390.25,11.99 4303.00,393.00,11.98 4304.75,394.65,11.97 4307.20,395.20,11.97"/>
    </edge>
    <edge id=":J8_8" function="internal">
        <lane id=":J8_8_0" index="0" speed="13.89" length="27.20" shape="4301.60,386.40,12.00 4301.60,413.60,12.00"/>
    </edge>
    <edge id=":J8_9" function="internal">
        <lane id=":J8_9_0" index="0" speed="9.94" length="5.18" shape="4301.60,386.40,12.00 4301.25,391.57,11.99"/>
    </edge>
    <edge id=":J8_16" function="internal">
        <lane id=":J8_16_0" index="0" speed="9.94" length="17.30" shape="4301.25,391.57,11.99 4301.05,394.45,11.98 4299.40,400.20,11.97 4296.65,403.65,11.96 4292.80,404.80,11.96"/>
    </edge>
    <edge id=":J8_10" function="internal">
        <lane id=":J8_10_0" index="0" speed="6.51" length="9.03" shape="4292.80,392.00,11.96 4295.25,391.65,11.97 4297.00,390.60,11.98 4298.05,388.85,11.99 4298.40,386.40,12.00"/>
    </edge>
    <edge id=":J8_11" function="internal">
        <lane id=":J8_11_0" index="0" speed="20.00" length="14.86" shape="4292.80,392.00,11.96 4297.12,392.50,11.96 4300.00,393.60,11.96 4302.88,394.70,11.96 4307.20,395.20,11.97"/>
        <lane id=":J8_11_1" index="1" speed="20.00" length="14.86" shape="4292.80,395.20,11.96 4297.12,395.70,11.96 4300.00,396.80,11.96 4302.88,397.90,11.96 4307.20,398.40,11.97"/>
    </edge>
    <edge id=":J8_13" function="internal">
        <lane id=":J8_13_0" index="0" speed="9.32" length="7.28" shape="4292.80,398.40,11.96 4296.65,399.35,11.96 4298.95,401.73,11.97"/>
    </edge>
    <edge id=":J8_17" function="internal">
        <lane id=":J8_17_0" index="0" speed="9.32" length="12.35" shape="4298.95,401.73,11.97 4299.40,402.20,11.97 4301.05,406.95,11.98 4301.60,413.60,12.00"/>
    </edge>
    <edge id=":J8_J7.-60_0" function="internal">
        <lane id=":J8_J7.-60_0_0" index="0" speed="20.00" length="8.27" shape="3874.00,408.00,9.39 3866.00,408.00,9.35"/>
        <lane id=":J8_J7.-60_0_1" index="1" speed="20.00" length="8.27" shape="3874.00,404.80,9.39 3866.00,404.80,9.35"/>
        <lane id=":J8_J7.-60_0_2" index="2" speed="20.00" length="8.27" shape="3874.00,404.80,9.39 3871.54,404.30,9.38 3870.00,403.20,9.37 3868.46,402.10,9.36 3866.00,401.60,9.35"/>
    </edge>
    <edge id=":W_J1.-60_0" function="internal">
        <lane id=":W_J1.-60_0_0" index="0" speed="20.00" length="8.27" shape="386.00,392.00,3.43 394.00,392.00,3.51"/>
        <lane id=":W_J1.-60_0_1" index="1" speed="20.00" length="8.27" shape="386.00,395.20,3.43 394.00,395.20,3.51"/>
        <lane id=":W_J1.-60_0_2" index="2" speed="20.00" length="8.27" shape="386.00,395.20,3.43 388.46,395.70,3.45 390.00,396.80,3.47 391.54,397.90,3.49 394.00,398.40,3.51"/>
    </edge>

    <edge id="E_J8" from="E" to="E_J8.-60" priority="-1" shape="4750.00,403.20,10.00 4360.00,403.20,11.73">
        <lane id="E_J8_0" index="0" speed="20.00" length="386.00" shape="4750.00,408.00,10.00 4364.00,408.00,11.71"/>
        <lane id="E_J8_1" index="1" speed="20.00" length="386.00" shape="4750.00,404.80,10.00 4364.00,404.80,11.71"/>
    </edge>
    <edge id="E_J8.-60" from="E_J8.-60" to="J8" priority="-1">
        <lane id="E_J8.-60_0" index="0" speed="20.00" length="48.80" shape="4356.00,408.00,11.75 4307.20,408.00,11.97"/>
        <lane id="E_J8.-60_1" index="1" speed="20.00" length="48.80" shape="4356.00,404.80,11.75 4307.20,404.80,11.97"/>
        <lane id="E_J8.-60_2" index="2" speed="20.00" length="48.80" shape="4356.00,401.60,11.75 4307.20,401.60,11.97"/>
    </edge>
    <edge id="J1_J2" from="J1" to="J1_J2.-60" priority="-1" shape="450.00,396.80,4.00 810.01,396.80,9.14">
        <lane id="J1_J2_0" index="0" speed="20.00" length="348.85" shape="457.20,392.00,4.10 806.01,392.00,9.08"/>
        <lane id="J1_J2_1" index="1" speed="20.00" length="348.85" shape="457.20,395.20,4.10 806.01,395.20,9.08"/>
    </edge>
    <edge id="J1_J2.-60" from="J1_J2.-60" to="J2" priority="-1">
        <lane id="J1_J2.-60_0" index="0" speed="20.00" length="48.80" shape="814.01,392.00,9.20 862.80,392.00,9.90"/>
        <lane id="J1_J2.-60_1" index="1" speed="20.00" length="48.80" shape="814.01,395.20,9.20 862.80,395.20,9.90"/>
        <lane id="J1_J2.-60_2" index="2" speed="20.00" length="48.80" shape="814.01,398.40,9.20 862.80,398.40,9.90"/>
    </edge>
    <edge id="J1_N1" from="J1" to="N1" priority="-1">
        <lane id="J1_N1_0" index="0" speed="13.89" length="386.40" shape="451.60,413.60,4.00 451.60,800.00,4.00"/>
    </edge>
    <edge id="J1_S1" from="J1" to="S1" priority="-1">
        <lane id="J1_S1_0" index="0" speed="13.89" length="386.40" shape="448.40,386.40,4.00 448.40,0.00,4.00"/>
    </edge>
    <edge id="J1_W" from="J1" to="W" priority="-1">
        <lane id="J1_W_0" index="0" speed="20.00" length="442.82" shape="442.80,404.80,3.94 0.00,404.80"/>
        <lane id="J1_W_1" index="1" speed="20.00" length="442.82" shape="442.80,401.60,3.94 0.00,401.60"/>
    </edge>
    <edge id="J2_J1" from="J2" to="J2_J1.-60" priority="-1" shape="870.00,403.20,10.00 509.99,403.20,4.86">
        <lane id="J2_J1_0" index="0" speed="20.00" length="348.85" shape="862.80,408.00,9.90 513.99,408.00,4.92"/>
        <lane id="J2_J1_1" index="1" speed="20.00" length="348.85" shape="862.80,404.80,9.90 513.99,404.80,4.92"/>
    </edge>
    <edge id="J2_J1.-60" from="J2_J1.-60" to="J1" priority="-1">
        <lane id="J2_J1.-60_0" index="0" speed="20.00" length="48.80" shape="505.99,408.00,4.80 457.20,408.00,4.10"/>
        <lane id="J2_J1.-60_1" index="1" speed="20.00" length="48.80" shape="505.99,404.80,4.80 457.20,404.80,4.10"/>
        <lane id="J2_J1.-60_2" index="2" speed="20.00" length="48.80" shape="505.99,401.60,4.80 457.20,401.60,4.10"/>
    </edge>
    <edge id="J2_J3" from="J2" to="J2_J3.-60" priority="-1" shape="870.00,396.80,10.00 1560.00,396.80,8.16">
        <lane id="J2_J3_0" index="0" speed="20.00" length="678.80" shape="877.20,392.00,9.98 1556.00,392.00,8.17"/>
        <lane id="J2_J3_1" index="1" speed="20.00" length="678.80" shape="877.20,395.20,9.98 1556.00,395.20,8.17"/>
    </edge>
    <edge id="J2_J3.-60" from="J2_J3.-60" to="J3" priority="-1">
        <lane id="J2_J3.-60_0" index="0" speed="20.00" length="48.80" shape="1564.00,392.00,8.15 1612.80,392.00,8.02"/>
        <lane id="J2_J3.-60_1" index="1" speed="20.00" length="48.80" shape="1564.00,395.20,8.15 1612.80,395.20,8.02"/>
        <lane id="J2_J3.-60_2" index="2" speed="20.00" length="48.80" shape="1564.00,398.40,8.15 1612.80,398.40,8.02"/>
    </edge>
    <edge id="J2_N2" from="J2" to="N2" priority="-1">
        <lane id="J2_N2_0" index="0" speed="13.89" length="386.40" shape="871.60,413.60,10.00 871.60,800.00,10.00"/>
    </edge>
    <edge id="J2_S2" from="J2" to="S2" priority="-1">
        <lane id="J2_S2_0" index="0" speed="13.89" length="386.40" shape="868.40,386.40,10.00 868.40,0.00,10.00"/>
    </edge>
    <edge id="J3_J2" from="J3" to="J3_J2.-60" priority="-1" shape="1620.00,403.20,8.00 930.00,403.20,9.84">
        <lane id="J3_J2_0" index="0" speed="20.00" length="678.80" shape="1612.80,408.00,8.02 934.00,408.00,9.83"/>
        <lane id="J3_J2_1" index="1" speed="20.00" length="678.80" shape="1612.80,404.80,8.02 934.00,404.80,9.83"/>
    </edge>
    <edge id="J3_J2.-60" from="J3_J2.-60" to="J2" priority="-1">
        <lane id="J3_J2.-60_0" index="0" speed="20.00" length="48.80" shape="926.00,408.00,9.85 877.20,408.00,9.98"/>
        <lane id="J3_J2.-60_1" index="1" speed="20.00" length="48.80" shape="926.00,404.80,9.85 877.20,404.80,9.98"/>
        <lane id="J3_J2.-60_2" index="2" speed="20.00" length="48.80" shape="926.00,401.60,9.85 877.20,401.60,9.98"/>
    </edge>
    <edge id="J3_J4" from="J3" to="J3_J4.-60" priority="-1" shape="1620.00,396.80,8.00 1950.01,396.80,13.08">
        <lane id="J3_J4_0" index="0" speed="20.00" length="318.85" shape="1627.20,392.00,8.11 1946.01,392.00,13.02"/>
        <lane id="J3_J4_1" index="1" speed="20.00" length="318.85" shape="1627.20,395.20,8.11 1946.01,395.20,13.02"/>
    </edge>
    <edge id="J3_J4.-60" from="J3_J4.-60" to="J4" priority="-1">
        <lane id="J3_J4.-60_0" index="0" speed="20.00" length="48.80" shape="1954.01,392.00,13.14 2002.80,392.00,13.89"/>
        <lane id="J3_J4.-60_1" index="1" speed="20.00" length="48.80" shape="1954.01,395.20,13.14 2002.80,395.20,13.89"/>
        <lane id="J3_J4.-60_2" index="2" speed="20.00" length="48.80" shape="1954.01,398.40,13.14 2002.80,398.40,13.89"/>
    </edge>
    <edge id="J3_N3" from="J3" to="N3" priority="-1">
        <lane id="J3_N3_0" index="0" speed="13.89" length="386.40" shape="1621.60,413.60,8.00 1621.60,800.00,8.00"/>
    </edge>
    <edge id="J3_S3" from="J3" to="S3" priority="-1">
        <lane id="J3_S3_0" index="0" speed="13.89" length="386.40" shape="1618.40,386.40,8.00 1618.40,0.00,8.00"/>
    </edge>
    <edge id="J4_J3" from="J4" to="J4_J3.-60" priority="-1" shape="2010.00,403.20,14.00 1679.99,403.20,8.92">
        <lane id="J4_J3_0" index="0" speed="20.00" length="318.85" shape="2002.80,408.00,13.89 1683.99,408.00,8.98"/>
        <lane id="J4_J3_1" index="1" speed="20.00" length="318.85" shape="2002.80,404.80,13.89 1683.99,404.80,8.98"/>
    </edge>
    <edge id="J4_J3.-60" from="J4_J3.-60" to="J3" priority="-1">
        <lane id="J4_J3.-60_0" index="0" speed="20.00" length="48.80" shape="1675.99,408.00,8.86 1627.20,408.00,8.11"/>
        <lane id="J4_J3.-60_1" index="1" speed="20.00" length="48.80" shape="1675.99,404.80,8.86 1627.20,404.80,8.11"/>
        <lane id="J4_J3.-60_2" index="2" speed="20.00" length="48.80" shape="1675.99,401.60,8.86 1627.20,401.60,8.11"/>
    </edge>
    <edge id="J4_J5" from="J4" to="J4_J5.-60" priority="-1" shape="2010.00,396.80,14.00 2580.00,396.80,6.76">
        <lane id="J4_J5_0" index="0" speed="20.00" length="558.85" shape="2017.20,392.00,13.91 2576.00,392.00,6.81"/>
        <lane id="J4_J5_1" index="1" speed="20.00" length="558.85" shape="2017.20,395.20,13.91 2576.00,395.20,6.81"/>
    </edge>
    <edge id="J4_J5.-60" from="J4_J5.-60" to="J5" priority="-1">
        <lane id="J4_J5.-60_0" index="0" speed="20.00" length="48.80" shape="2584.00,392.00,6.71 2632.80,392.00,6.09"/>
        <lane id="J4_J5.-60_1" index="1" speed="20.00" length="48.80" shape="2584.00,395.20,6.71 2632.80,395.20,6.09"/>
        <lane id="J4_J5.-60_2" index="2" speed="20.00" length="48.80" shape="2584.00,398.40,6.71 2632.80,398.40,6.09"/>
    </edge>
    <edge id="J4_N4" from="J4" to="N4" priority="-1">
        <lane id="J4_N4_0" index="0" speed="13.89" length="386.40" shape="2011.60,413.60,14.00 2011.60,800.00,14.00"/>
    </edge>
    <edge id="J4_S4" from="J4" to="S4" priority="-1">
        <lane id="J4_S4_0" index="0" speed="13.89" length="386.40" shape="2008.40,386.40,14.00 2008.40,0.00,14.00"/>
    </edge>
    <edge id="J5_J4" from="J5" to="J5_J4.-60" priority="-1" shape="2640.00,403.20,6.00 2070.00,403.20,13.24">
        <lane id="J5_J4_0" index="0" speed="20.00" length="558.85" shape="2632.80,408.00,6.09 2074.00,408.00,13.19"/>
        <lane id="J5_J4_1" index="1" speed="20.00" length="558.85" shape="2632.80,404.80,6.09 2074.00,404.80,13.19"/>
    </edge>
    <edge id="J5_J4.-60" from="J5_J4.-60" to="J4" priority="-1">
        <lane id="J5_J4.-60_0" index="0" speed="20.00" length="48.80" shape="2066.00,408.00,13.29 2017.20,408.00,13.91"/>
        <lane id="J5_J4.-60_1" index="1" speed="20.00" length="48.80" shape="2066.00,404.80,13.29 2017.20,404.80,13.91"/>
        <lane id="J5_J4.-60_2" index="2" speed="20.00" length="48.80" shape="2066.00,401.60,13.29 2017.20,401.60,13.91"/>
    </edge>
    <edge id="J5_J6" from="J5" to="J5_J6.-60" priority="-1" shape="2640.00,396.80,6.00 3000.00,396.80,2.57">
        <lane id="J5_J6_0" index="0" speed="20.00" length="348.82" shape="2647.20,392.00,5.93 2996.00,392.00,2.61"/>
        <lane id="J5_J6_1" index="1" speed="20.00" length="348.82" shape="2647.20,395.20,5.93 2996.00,395.20,2.61"/>
    </edge>
    <edge id="J5_J6.-60" from="J5_J6.-60" to="J6" priority="-1">
        <lane id="J5_J6.-60_0" index="0" speed="20.00" length="48.80" shape="3004.00,392.00,2.53 3052.80,392.00,2.07"/>
        <lane id="J5_J6.-60_1" index="1" speed="20.00" length="48.80" shape="3004.00,395.20,2.53 3052.80,395.20,2.07"/>
        <lane id="J5_J6.-60_2" index="2" speed="20.00" length="48.80" shape="3004.00,398.40,2.53 3052.80,398.40,2.07"/>
    </edge>
    <edge id="J5_N5" from="J5" to="N5" priority="-1">
        <lane id="J5_N5_0" index="0" speed="13.89" length="386.40" shape="2641.60,413.60,6.00 2641.60,800.00,6.00"/>
    </edge>
    <edge id="J5_S5" from="J5" to="S5" priority="-1">
        <lane id="J5_S5_0" index="0" speed="13.89" length="386.40" shape="2638.40,386.40,6.00 2638.40,0.00,6.00"/>
    </edge>
    <edge id="J6_J5" from="J6" to="J6_J5.-60" priority="-1" shape="3060.00,403.20,2.00 2700.00,403.20,5.43">
        <lane id="J6_J5_0" index="0" speed="20.00" length="348.82" shape="3052.80,408.00,2.07 2704.00,408.00,5.39"/>
        <lane id="J6_J5_1" index="1" speed="20.00" length="348.82" shape="3052.80,404.80,2.07 2704.00,404.80,5.39"/>
    </edge>
    <edge id="J6_J5.-60" from="J6_J5.-60" to="J5" priority="-1">
        <lane id="J6_J5.-60_0" index="0" speed="20.00" length="48.80" shape="2696.00,408.00,5.47 2647.20,408.00,5.93"/>
        <lane id="J6_J5.-60_1" index="1" speed="20.00" length="48.80" shape="2696.00,404.80,5.47 2647.20,404.80,5.93"/>
        <lane id="J6_J5.-60_2" index="2" speed="20.00" length="48.80" shape="2696.00,401.60,5.47 2647.20,401.60,5.93"/>
    </edge>
    <edge id="J6_J7" from="J6" to="J6_J7.-60" priority="-1" shape="3060.00,396.80,2.00 3750.00,396.80,8.44">
        <lane id="J6_J7_0" index="0" speed="20.00" length="678.83" shape="3067.20,392.00,2.07 3746.00,392.00,8.40"/>
        <lane id="J6_J7_1" index="1" speed="20.00" length="678.83" shape="3067.20,395.20,2.07 3746.00,395.20,8.40"/>
    </edge>
    <edge id="J6_J7.-60" from="J6_J7.-60" to="J7" priority="-1">
        <lane id="J6_J7.-60_0" index="0" speed="20.00" length="48.80" shape="3754.00,392.00,8.48 3802.80,392.00,8.93"/>
        <lane id="J6_J7.-60_1" index="1" speed="20.00" length="48.80" shape="3754.00,395.20,8.48 3802.80,395.20,8.93"/>
        <lane id="J6_J7.-60_2" index="2" speed="20.00" length="48.80" shape="3754.00,398.40,8.48 3802.80,398.40,8.93"/>
    </edge>
    <edge id="J6_N6" from="J6" to="N6" priority="-1">
        <lane id="J6_N6_0" index="0" speed="13.89" length="386.40" shape="3061.60,413.60,2.00 3061.60,800.00,2.00"/>
    </edge>
    <edge id="J6_S6" from="J6" to="S6" priority="-1">
        <lane id="J6_S6_0" index="0" speed="13.89" length="386.40" shape="3058.40,386.40,2.00 3058.40,0.00,2.00"/>
    </edge>
    <edge id="J7_J6" from="J7" to="J7_J6.-60" priority="-1" shape="3810.00,403.20,9.00 3120.00,403.20,2.56">
        <lane id="J7_J6_0" index="0" speed="20.00" length="678.83" shape="3802.80,408.00,8.93 3124.00,408.00,2.60"/>
        <lane id="J7_J6_1" index="1" speed="20.00" length="678.83" shape="3802.80,404.80,8.93 3124.00,404.80,2.60"/>
    </edge>
    <edge id="J7_J6.-60" from="J7_J6.-60" to="J6" priority="-1">
        <lane id="J7_J6.-60_0" index="0" speed="20.00" length="48.80" shape="3116.00,408.00,2.52 3067.20,408.00,2.07"/>
        <lane id="J7_J6.-60_1" index="1" speed="20.00" length="48.80" shape="3116.00,404.80,2.52 3067.20,404.80,2.07"/>
        <lane id="J7_J6.-60_2" index="2" speed="20.00" length="48.80" shape="3116.00,401.60,2.52 3067.20,401.60,2.07"/>
    </edge>
    <edge id="J7_J8" from="J7" to="J7_J8.-60" priority="-1" shape="3810.00,396.80,9.00 4240.00,396.80,11.63">
        <lane id="J7_J8_0" index="0" speed="20.00" length="418.81" shape="3817.20,392.00,9.04 4236.00,392.00,11.61"/>
        <lane id="J7_J8_1" index="1" speed="20.00" length="418.81" shape="3817.20,395.20,9.04 4236.00,395.20,11.61"/>
    </edge>
    <edge id="J7_J8.-60" from="J7_J8.-60" to="J8" priority="-1">
        <lane id="J7_J8.-60_0" index="0" speed="20.00" length="48.80" shape="4244.00,392.00,11.65 4292.80,392.00,11.96"/>
        <lane id="J7_J8.-60_1" index="1" speed="20.00" length="48.80" shape="4244.00,395.20,11.65 4292.80,395.20,11.96"/>
        <lane id="J7_J8.-60_2" index="2" speed="20.00" length="48.80" shape="4244.00,398.40,11.65 4292.80,398.40,11.96"/>
    </edge>
    <edge id="J7_N7" from="J7" to="N7" priority="-1">
        <lane id="J7_N7_0" index="0" speed="13.89" length="386.40" shape="3811.60,413.60,9.00 3811.60,800.00,9.00"/>
    </edge>
    <edge id="J7_S7" from="J7" to="S7" priority="-1">
        <lane id="J7_S7_0" index="0" speed="13.89" length="386.40" shape="3808.40,386.40,9.00 3808.40,0.00,9.00"/>
    </edge>
    <edge id="J8_E" from="J8" to="E" priority="-1">
        <lane id="J8_E_0" index="0" speed="20.00" length="442.80" shape="4307.20,395.20,11.97 4750.00,395.20,10.00"/>
        <lane id="J8_E_1" index="1" speed="20.00" length="442.80" shape="4307.20,398.40,11.97 4750.00,398.40,10.00"/>
    </edge>
    <edge id="J8_J7" from="J8" to="J8_J7.-60" priority="-1" shape="4300.00,403.20,12.00 3870.00,403.20,9.37">
        <lane id="J8_J7_0" index="0" speed="20.00" length="418.81" shape="4292.80,408.00,11.96 3874.00,408.00,9.39"/>
        <lane id="J8_J7_1" index="1" speed="20.00" length="418.81" shape="4292.80,404.80,11.96 3874.00,404.80,9.39"/>
    </edge>
    <edge id="J8_J7.-60" from="J8_J7.-60" to="J7" priority="-1">
        <lane id="J8_J7.-60_0" index="0" speed="20.00" length="48.80" shape="3866.00,408.00,9.35 3817.20,408.00,9.04"/>
        <lane id="J8_J7.-60_1" index="1" speed="20.00" length="48.80" shape="3866.00,404.80,9.35 3817.20,404.80,9.04"/>
        <lane id="J8_J7.-60_2" index="2" speed="20.00" length="48.80" shape="3866.00,401.60,9.35 3817.20,401.60,9.04"/>
    </edge>
    <edge id="J8_N8" from="J8" to="N8" priority="-1">
        <lane id="J8_N8_0" index="0" speed="13.89" length="386.40" shape="4301.60,413.60,12.00 4301.60,800.00,12.00"/>
    </edge>
    <edge id="J8_S8" from="J8" to="S8" priority="-1">
        <lane id="J8_S8_0" index="0" speed="13.89" length="386.40" shape="4298.40,386.40,12.00 4298.40,0.00,12.00"/>
    </edge>
    <edge id="N1_J1" from="N1" to="J1" priority="-1">
        <lane id="N1_J1_0" index="0" speed="13.89" length="386.40" shape="448.40,800.00,4.00 448.40,413.60,4.00"/>
    </edge>
    <edge id="N2_J2" from="N2" to="J2" priority="-1">
        <lane id="N2_J2_0" index="0" speed="13.89" length="386.40" shape="868.40,800.00,10.00 868.40,413.60,10.00"/>
    </edge>
    <edge id="N3_J3" from="N3" to="J3" priority="-1">
        <lane id="N3_J3_0" index="0" speed="13.89" length="386.40" shape="1618.40,800.00,8.00 1618.40,413.60,8.00"/>
    </edge>
    <edge id="N4_J4" from="N4" to="J4" priority="-1">
        <lane id="N4_J4_0" index="0" speed="13.89" length="386.40" shape="2008.40,800.00,14.00 2008.40,413.60,14.00"/>
    </edge>
    <edge id="N5_J5" from="N5" to="J5" priority="-1">
        <lane id="N5_J5_0" index="0" speed="13.89" length="386.40" shape="2638.40,800.00,6.00 2638.40,413.60,6.00"/>
    </edge>
    <edge id="N6_J6" from="N6" to="J6" priority="-1">
        <lane id="N6_J6_0" index="0" speed="13.89" length="386.40" shape="3058.40,800.00,2.00 3058.40,413.60,2.00"/>
    </edge>
    <edge id="N7_J7" from="N7" to="J7" priority="-1">
        <lane id="N7_J7_0" index="0" speed="13.89" length="386.40" shape="3808.40,800.00,9.00 3808.40,413.60,9.00"/>
    </edge>
    <edge id="N8_J8" from="N8" to="J8" priority="-1">
        <lane id="N8_J8_0" index="0" speed="13.89" length="386.40" shape="4298.40,800.00,12.00 4298.40,413.60,12.00"/>
    </edge>
    <edge id="S1_J1" from="S1" to="J1" priority="-1">
        <lane id="S1_J1_0" index="0" speed="13.89" length="386.40" shape="451.60,0.00,4.00 451.60,386.40,4.00"/>
    </edge>
    <edge id="S2_J2" from="S2" to="J2" priority="-1">
        <lane id="S2_J2_0" index="0" speed="13.89" length="386.40" shape="871.60,0.00,10.00 871.60,386.40,10.00"/>
    </edge>
    <edge id="S3_J3" from="S3" to="J3" priority="-1">
        <lane id="S3_J3_0" index="0" speed="13.89" length="386.40" shape="1621.60,0.00,8.00 1621.60,386.40,8.00"/>
    </edge>
    <edge id="S4_J4" from="S4" to="J4" priority="-1">
        <lane id="S4_J4_0" index="0" speed="13.89" length="386.40" shape="2011.60,0.00,14.00 2011.60,386.40,14.00"/>
    </edge>
    <edge id="S5_J5" from="S5" to="J5" priority="-1">
        <lane id="S5_J5_0" index="0" speed="13.89" length="386.40" shape="2641.60,0.00,6.00 2641.60,386.40,6.00"/>
    </edge>
    <edge id="S6_J6" from="S6" to="J6" priority="-1">
        <lane id="S6_J6_0" index="0" speed="13.89" length="386.40" shape="3061.60,0.00,2.00 3061.60,386.40,2.00"/>
    </edge>
    <edge id="S7_J7" from="S7" to="J7" priority="-1">
        <lane id="S7_J7_0" index="0" speed="13.89" length="386.40" shape="3811.60,0.00,9.00 3811.60,386.40,9.00"/>
    </edge>
    <edge id="S8_J8" from="S8" to="J8" priority="-1">
        <lane id="S8_J8_0" index="0" speed="13.89" length="386.40" shape="4301.60,0.00,12.00 4301.60,386.40,12.00"/>
    </edge>
    <edge id="W_J1" from="W" to="W_J1.-60" priority="-1" shape="0.00,396.80 390.00,396.80,3.47">
        <lane id="W_J1_0" index="0" speed="20.00" length="386.02" shape="0.00,392.00 386.00,392.00,3.43"/>
        <lane id="W_J1_1" index="1" speed="20.00" length="386.02" shape="0.00,395.20 386.00,395.20,3.43"/>
    </edge>
    <edge id="W_J1.-60" from="W_J1.-60" to="J1" priority="-1">
        <lane id="W_J1.-60_0" index="0" speed="20.00" length="48.80" shape="394.00,392.00,3.51 442.80,392.00,3.94"/>
        <lane id="W_J1.-60_1" index="1" speed="20.00" length="48.80" shape="394.00,395.20,3.51 442.80,395.20,3.94"/>
        <lane id="W_J1.-60_2" index="2" speed="20.00" length="48.80" shape="394.00,398.40,3.51 442.80,398.40,3.94"/>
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
    <tlLogic id="J3" type="actuated" programID="0" offset="0">
        <phase duration="35" state="rrrGGGrrrrGGGr" minDur="9" maxDur="50"/>
        <phase duration="5"  state="rrryyyrrrryyyr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrG" minDur="9" maxDur="50"/>
        <phase duration="5"  state="rrrrrryrrrrrry"/>
        <phase duration="34" state="GGgrrrrGGgrrrr" minDur="5" maxDur="50"/>
        <phase duration="5"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="J4" type="actuated" programID="0" offset="0">
        <phase duration="35" state="rrrGGGrrrrGGGr" minDur="9" maxDur="50"/>
        <phase duration="5"  state="rrryyyrrrryyyr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrG" minDur="9" maxDur="50"/>
        <phase duration="5"  state="rrrrrryrrrrrry"/>
        <phase duration="34" state="GGgrrrrGGgrrrr" minDur="5" maxDur="50"/>
        <phase duration="5"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="J5" type="actuated" programID="0" offset="0">
        <phase duration="35" state="rrrGGGrrrrGGGr" minDur="9" maxDur="50"/>
        <phase duration="5"  state="rrryyyrrrryyyr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrG" minDur="9" maxDur="50"/>
        <phase duration="5"  state="rrrrrryrrrrrry"/>
        <phase duration="34" state="GGgrrrrGGgrrrr" minDur="5" maxDur="50"/>
        <phase duration="5"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="J6" type="actuated" programID="0" offset="0">
        <phase duration="35" state="rrrGGGrrrrGGGr" minDur="9" maxDur="50"/>
        <phase duration="5"  state="rrryyyrrrryyyr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrG" minDur="9" maxDur="50"/>
        <phase duration="5"  state="rrrrrryrrrrrry"/>
        <phase duration="34" state="GGgrrrrGGgrrrr" minDur="5" maxDur="50"/>
        <phase duration="5"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="J7" type="actuated" programID="0" offset="0">
        <phase duration="35" state="rrrGGGrrrrGGGr" minDur="9" maxDur="50"/>
        <phase duration="5"  state="rrryyyrrrryyyr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrG" minDur="9" maxDur="50"/>
        <phase duration="5"  state="rrrrrryrrrrrry"/>
        <phase duration="34" state="GGgrrrrGGgrrrr" minDur="5" maxDur="50"/>
        <phase duration="5"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="J8" type="actuated" programID="0" offset="0">
        <phase duration="35" state="rrrGGGrrrrGGGr" minDur="9" maxDur="50"/>
        <phase duration="5"  state="rrryyyrrrryyyr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrG" minDur="9" maxDur="50"/>
        <phase duration="5"  state="rrrrrryrrrrrry"/>
        <phase duration="34" state="GGgrrrrGGgrrrr" minDur="5" maxDur="50"/>
        <phase duration="5"  state="yyyrrrryyyrrrr"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="4750.00" y="400.00" z="10.00" incLanes="J8_E_0 J8_E_1" intLanes="" shape="4750.00,403.20,10.00 4750.00,393.60,10.00 4750.00,400.00,10.00"/>
    <junction id="E_J8.-60" type="priority" x="4360.00" y="400.00" z="11.73" incLanes="E_J8_0 E_J8_1" intLanes=":E_J8.-60_0_0 :E_J8.-60_0_1 :E_J8.-60_0_2" shape="4364.00,409.60,11.73 4364.00,403.20,11.73 4360.97,402.37,11.73 4359.03,400.83,11.73 4357.79,400.24,11.73 4356.00,400.00,11.73 4356.00,409.60,11.73">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J1" type="traffic_light" x="450.00" y="400.00" z="4.00" incLanes="N1_J1_0 J2_J1.-60_0 J2_J1.-60_1 J2_J1.-60_2 S1_J1_0 W_J1.-60_0 W_J1.-60_1 W_J1.-60_2" intLanes=":J1_0_0 :J1_1_0 :J1_14_0 :J1_3_0 :J1_4_0 :J1_4_1 :J1_15_0 :J1_7_0 :J1_8_0 :J1_16_0 :J1_10_0 :J1_11_0 :J1_11_1 :J1_17_0" shape="446.80,413.60,4.00 453.20,413.60,4.00 453.64,411.38,4.00 454.20,410.60,4.00 454.98,410.04,4.00 455.98,409.71,4.00 457.20,409.60,4.00 457.20,390.40,4.00 454.98,389.96,4.00 454.20,389.40,4.00 453.64,388.62,4.00 453.31,387.62,4.00 453.20,386.40,4.00 446.80,386.40,4.00 446.36,388.62,4.00 445.80,389.40,4.00 445.02,389.96,4.00 444.02,390.29,4.00 442.80,390.40,4.00 442.80,406.40,4.00 445.02,407.20,4.00 445.80,408.20,4.00 446.36,409.60,4.00 446.69,411.40,4.00">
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
    <junction id="J1_J2.-60" type="priority" x="810.01" y="400.00" z="9.14" incLanes="J1_J2_0 J1_J2_1" intLanes=":J1_J2.-60_0_0 :J1_J2.-60_0_1 :J1_J2.-60_0_2" shape="814.01,400.00,9.14 814.01,390.40,9.14 806.01,390.40,9.14 806.01,396.80,9.14 809.04,397.63,9.14 810.98,399.17,9.14 812.22,399.76,9.14">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2" type="traffic_light" x="870.00" y="400.00" z="10.00" incLanes="N2_J2_0 J3_J2.-60_0 J3_J2.-60_1 J3_J2.-60_2 S2_J2_0 J1_J2.-60_0 J1_J2.-60_1 J1_J2.-60_2" intLanes=":J2_0_0 :J2_1_0 :J2_14_0 :J2_3_0 :J2_4_0 :J2_4_1 :J2_15_0 :J2_7_0 :J2_8_0 :J2_16_0 :J2_10_0 :J2_11_0 :J2_11_1 :J2_17_0" shape="866.80,413.60,10.00 873.20,413.60,10.00 873.64,411.38,10.00 874.20,410.60,10.00 874.98,410.04,10.00 875.98,409.71,10.00 877.20,409.60,10.00 877.20,390.40,10.00 874.98,389.96,10.00 874.20,389.40,10.00 873.64,388.62,10.00 873.31,387.62,10.00 873.20,386.40,10.00 866.80,386.40,10.00 866.36,388.62,10.00 865.80,389.40,10.00 865.02,389.96,10.00 864.02,390.29,10.00 862.80,390.40,10.00 862.80,409.60,10.00 865.02,410.04,10.00 865.80,410.60,10.00 866.36,411.38,10.00 866.69,412.38,10.00">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="J2_J1.-60" type="priority" x="509.99" y="400.00" z="4.86" incLanes="J2_J1_0 J2_J1_1" intLanes=":J2_J1.-60_0_0 :J2_J1.-60_0_1 :J2_J1.-60_0_2" shape="513.99,409.60,4.86 513.99,403.20,4.86 510.96,402.37,4.86 509.02,400.83,4.86 507.78,400.24,4.86 505.99,400.00,4.86 505.99,409.60,4.86">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J2_J3.-60" type="priority" x="1560.00" y="400.00" z="8.16" incLanes="J2_J3_0 J2_J3_1" intLanes=":J2_J3.-60_0_0 :J2_J3.-60_0_1 :J2_J3.-60_0_2" shape="1564.00,400.00,8.16 1564.00,390.40,8.16 1556.00,390.40,8.16 1556.00,396.80,8.16 1559.03,397.63,8.16 1560.97,399.17,8.16 1562.21,399.76,8.16">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3" type="traffic_light" x="1620.00" y="400.00" z="8.00" incLanes="N3_J3_0 J4_J3.-60_0 J4_J3.-60_1 J4_J3.-60_2 S3_J3_0 J2_J3.-60_0 J2_J3.-60_1 J2_J3.-60_2" intLanes=":J3_0_0 :J3_1_0 :J3_14_0 :J3_3_0 :J3_4_0 :J3_4_1 :J3_15_0 :J3_7_0 :J3_8_0 :J3_16_0 :J3_10_0 :J3_11_0 :J3_11_1 :J3_17_0" shape="1616.80,413.60,8.00 1623.20,413.60,8.00 1623.64,411.38,8.00 1624.20,410.60,8.00 1624.98,410.04,8.00 1625.98,409.71,8.00 1627.20,409.60,8.00 1627.20,390.40,8.00 1624.98,389.96,8.00 1624.20,389.40,8.00 1623.64,388.62,8.00 1623.31,387.62,8.00 1623.20,386.40,8.00 1616.80,386.40,8.00 1616.36,388.62,8.00 1615.80,389.40,8.00 1615.02,389.96,8.00 1614.02,390.29,8.00 1612.80,390.40,8.00 1612.80,409.60,8.00 1615.02,410.04,8.00 1615.80,410.60,8.00 1616.36,411.38,8.00 1616.69,412.38,8.00">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="J3_J2.-60" type="priority" x="930.00" y="400.00" z="9.84" incLanes="J3_J2_0 J3_J2_1" intLanes=":J3_J2.-60_0_0 :J3_J2.-60_0_1 :J3_J2.-60_0_2" shape="934.00,409.60,9.84 934.00,403.20,9.84 930.97,402.37,9.84 929.03,400.83,9.84 927.79,400.24,9.84 926.00,400.00,9.84 926.00,409.60,9.84">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J3_J4.-60" type="priority" x="1950.01" y="400.00" z="13.08" incLanes="J3_J4_0 J3_J4_1" intLanes=":J3_J4.-60_0_0 :J3_J4.-60_0_1 :J3_J4.-60_0_2" shape="1954.01,400.00,13.08 1954.01,390.40,13.08 1946.01,390.40,13.08 1946.01,396.80,13.08 1949.04,397.63,13.08 1950.98,399.17,13.08 1952.22,399.76,13.08">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4" type="traffic_light" x="2010.00" y="400.00" z="14.00" incLanes="N4_J4_0 J5_J4.-60_0 J5_J4.-60_1 J5_J4.-60_2 S4_J4_0 J3_J4.-60_0 J3_J4.-60_1 J3_J4.-60_2" intLanes=":J4_0_0 :J4_1_0 :J4_14_0 :J4_3_0 :J4_4_0 :J4_4_1 :J4_15_0 :J4_7_0 :J4_8_0 :J4_16_0 :J4_10_0 :J4_11_0 :J4_11_1 :J4_17_0" shape="2006.80,413.60,14.00 2013.20,413.60,14.00 2013.64,411.38,14.00 2014.20,410.60,14.00 2014.98,410.04,14.00 2015.98,409.71,14.00 2017.20,409.60,14.00 2017.20,390.40,14.00 2014.98,389.96,14.00 2014.20,389.40,14.00 2013.64,388.62,14.00 2013.31,387.62,14.00 2013.20,386.40,14.00 2006.80,386.40,14.00 2006.36,388.62,14.00 2005.80,389.40,14.00 2005.02,389.96,14.00 2004.02,390.29,14.00 2002.80,390.40,14.00 2002.80,409.60,14.00 2005.02,410.04,14.00 2005.80,410.60,14.00 2006.36,411.38,14.00 2006.69,412.38,14.00">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="J4_J3.-60" type="priority" x="1679.99" y="400.00" z="8.92" incLanes="J4_J3_0 J4_J3_1" intLanes=":J4_J3.-60_0_0 :J4_J3.-60_0_1 :J4_J3.-60_0_2" shape="1683.99,409.60,8.92 1683.99,403.20,8.92 1680.96,402.37,8.92 1679.02,400.83,8.92 1677.78,400.24,8.92 1675.99,400.00,8.92 1675.99,409.60,8.92">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J4_J5.-60" type="priority" x="2580.00" y="400.00" z="6.76" incLanes="J4_J5_0 J4_J5_1" intLanes=":J4_J5.-60_0_0 :J4_J5.-60_0_1 :J4_J5.-60_0_2" shape="2584.00,400.00,6.76 2584.00,390.40,6.76 2576.00,390.40,6.76 2576.00,396.80,6.76 2579.03,397.63,6.76 2580.97,399.17,6.76 2582.21,399.76,6.76">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J5" type="traffic_light" x="2640.00" y="400.00" z="6.00" incLanes="N5_J5_0 J6_J5.-60_0 J6_J5.-60_1 J6_J5.-60_2 S5_J5_0 J4_J5.-60_0 J4_J5.-60_1 J4_J5.-60_2" intLanes=":J5_0_0 :J5_1_0 :J5_14_0 :J5_3_0 :J5_4_0 :J5_4_1 :J5_15_0 :J5_7_0 :J5_8_0 :J5_16_0 :J5_10_0 :J5_11_0 :J5_11_1 :J5_17_0" shape="2636.80,413.60,6.00 2643.20,413.60,6.00 2643.64,411.38,6.00 2644.20,410.60,6.00 2644.98,410.04,6.00 2645.98,409.71,6.00 2647.20,409.60,6.00 2647.20,390.40,6.00 2644.98,389.96,6.00 2644.20,389.40,6.00 2643.64,388.62,6.00 2643.31,387.62,6.00 2643.20,386.40,6.00 2636.80,386.40,6.00 2636.36,388.62,6.00 2635.80,389.40,6.00 2635.02,389.96,6.00 2634.02,390.29,6.00 2632.80,390.40,6.00 2632.80,409.60,6.00 2635.02,410.04,6.00 2635.80,410.60,6.00 2636.36,411.38,6.00 2636.69,412.38,6.00">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="J5_J4.-60" type="priority" x="2070.00" y="400.00" z="13.24" incLanes="J5_J4_0 J5_J4_1" intLanes=":J5_J4.-60_0_0 :J5_J4.-60_0_1 :J5_J4.-60_0_2" shape="2074.00,409.60,13.24 2074.00,403.20,13.24 2070.97,402.37,13.24 2069.03,400.83,13.24 2067.79,400.24,13.24 2066.00,400.00,13.24 2066.00,409.60,13.24">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J5_J6.-60" type="priority" x="3000.00" y="400.00" z="2.57" incLanes="J5_J6_0 J5_J6_1" intLanes=":J5_J6.-60_0_0 :J5_J6.-60_0_1 :J5_J6.-60_0_2" shape="3004.00,400.00,2.57 3004.00,390.40,2.57 2996.00,390.40,2.57 2996.00,396.80,2.57 2999.03,397.63,2.57 3000.97,399.17,2.57 3002.21,399.76,2.57">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J6" type="traffic_light" x="3060.00" y="400.00" z="2.00" incLanes="N6_J6_0 J7_J6.-60_0 J7_J6.-60_1 J7_J6.-60_2 S6_J6_0 J5_J6.-60_0 J5_J6.-60_1 J5_J6.-60_2" intLanes=":J6_0_0 :J6_1_0 :J6_14_0 :J6_3_0 :J6_4_0 :J6_4_1 :J6_15_0 :J6_7_0 :J6_8_0 :J6_16_0 :J6_10_0 :J6_11_0 :J6_11_1 :J6_17_0" shape="3056.80,413.60,2.00 3063.20,413.60,2.00 3063.64,411.38,2.00 3064.20,410.60,2.00 3064.98,410.04,2.00 3065.98,409.71,2.00 3067.20,409.60,2.00 3067.20,390.40,2.00 3064.98,389.96,2.00 3064.20,389.40,2.00 3063.64,388.62,2.00 3063.31,387.62,2.00 3063.20,386.40,2.00 3056.80,386.40,2.00 3056.36,388.62,2.00 3055.80,389.40,2.00 3055.02,389.96,2.00 3054.02,390.29,2.00 3052.80,390.40,2.00 3052.80,409.60,2.00 3055.02,410.04,2.00 3055.80,410.60,2.00 3056.36,411.38,2.00 3056.69,412.38,2.00">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="J6_J5.-60" type="priority" x="2700.00" y="400.00" z="5.43" incLanes="J6_J5_0 J6_J5_1" intLanes=":J6_J5.-60_0_0 :J6_J5.-60_0_1 :J6_J5.-60_0_2" shape="2704.00,409.60,5.43 2704.00,403.20,5.43 2700.97,402.37,5.43 2699.03,400.83,5.43 2697.79,400.24,5.43 2696.00,400.00,5.43 2696.00,409.60,5.43">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J6_J7.-60" type="priority" x="3750.00" y="400.00" z="8.44" incLanes="J6_J7_0 J6_J7_1" intLanes=":J6_J7.-60_0_0 :J6_J7.-60_0_1 :J6_J7.-60_0_2" shape="3754.00,400.00,8.44 3754.00,390.40,8.44 3746.00,390.40,8.44 3746.00,396.80,8.44 3749.03,397.63,8.44 3750.97,399.17,8.44 3752.21,399.76,8.44">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J7" type="traffic_light" x="3810.00" y="400.00" z="9.00" incLanes="N7_J7_0 J8_J7.-60_0 J8_J7.-60_1 J8_J7.-60_2 S7_J7_0 J6_J7.-60_0 J6_J7.-60_1 J6_J7.-60_2" intLanes=":J7_0_0 :J7_1_0 :J7_14_0 :J7_3_0 :J7_4_0 :J7_4_1 :J7_15_0 :J7_7_0 :J7_8_0 :J7_16_0 :J7_10_0 :J7_11_0 :J7_11_1 :J7_17_0" shape="3806.80,413.60,9.00 3813.20,413.60,9.00 3813.64,411.38,9.00 3814.20,410.60,9.00 3814.98,410.04,9.00 3815.98,409.71,9.00 3817.20,409.60,9.00 3817.20,390.40,9.00 3814.98,389.96,9.00 3814.20,389.40,9.00 3813.64,388.62,9.00 3813.31,387.62,9.00 3813.20,386.40,9.00 3806.80,386.40,9.00 3806.36,388.62,9.00 3805.80,389.40,9.00 3805.02,389.96,9.00 3804.02,390.29,9.00 3802.80,390.40,9.00 3802.80,409.60,9.00 3805.02,410.04,9.00 3805.80,410.60,9.00 3806.36,411.38,9.00 3806.69,412.38,9.00">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="J7_J6.-60" type="priority" x="3120.00" y="400.00" z="2.56" incLanes="J7_J6_0 J7_J6_1" intLanes=":J7_J6.-60_0_0 :J7_J6.-60_0_1 :J7_J6.-60_0_2" shape="3124.00,409.60,2.56 3124.00,403.20,2.56 3120.97,402.37,2.56 3119.03,400.83,2.56 3117.79,400.24,2.56 3116.00,400.00,2.56 3116.00,409.60,2.56">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J7_J8.-60" type="priority" x="4240.00" y="400.00" z="11.63" incLanes="J7_J8_0 J7_J8_1" intLanes=":J7_J8.-60_0_0 :J7_J8.-60_0_1 :J7_J8.-60_0_2" shape="4244.00,400.00,11.63 4244.00,390.40,11.63 4236.00,390.40,11.63 4236.00,396.80,11.63 4239.03,397.63,11.63 4240.97,399.17,11.63 4242.21,399.76,11.63">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="J8" type="traffic_light" x="4300.00" y="400.00" z="12.00" incLanes="N8_J8_0 E_J8.-60_0 E_J8.-60_1 E_J8.-60_2 S8_J8_0 J7_J8.-60_0 J7_J8.-60_1 J7_J8.-60_2" intLanes=":J8_0_0 :J8_1_0 :J8_14_0 :J8_3_0 :J8_4_0 :J8_4_1 :J8_15_0 :J8_7_0 :J8_8_0 :J8_16_0 :J8_10_0 :J8_11_0 :J8_11_1 :J8_17_0" shape="4296.80,413.60,12.00 4303.20,413.60,12.00 4303.64,411.38,12.00 4304.20,410.60,12.00 4304.98,410.04,12.00 4305.98,409.71,12.00 4307.20,409.60,12.00 4307.20,393.60,12.00 4304.98,392.80,12.00 4304.20,391.80,12.00 4303.64,390.40,12.00 4303.31,388.60,12.00 4303.20,386.40,12.00 4296.80,386.40,12.00 4296.36,388.62,12.00 4295.80,389.40,12.00 4295.02,389.96,12.00 4294.02,390.29,12.00 4292.80,390.40,12.00 4292.80,409.60,12.00 4295.02,410.04,12.00 4295.80,410.60,12.00 4296.36,411.38,12.00 4296.69,412.38,12.00">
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
    <junction id="J8_J7.-60" type="priority" x="3870.00" y="400.00" z="9.37" incLanes="J8_J7_0 J8_J7_1" intLanes=":J8_J7.-60_0_0 :J8_J7.-60_0_1 :J8_J7.-60_0_2" shape="3874.00,409.60,9.37 3874.00,403.20,9.37 3870.97,402.37,9.37 3869.03,400.83,9.37 3867.79,400.24,9.37 3866.00,400.00,9.37 3866.00,409.60,9.37">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="N1" type="dead_end" x="450.00" y="800.00" z="4.00" incLanes="J1_N1_0" intLanes="" shape="450.00,800.00,4.00 453.20,800.00,4.00 450.00,800.00,4.00"/>
    <junction id="N2" type="dead_end" x="870.00" y="800.00" z="10.00" incLanes="J2_N2_0" intLanes="" shape="870.00,800.00,10.00 873.20,800.00,10.00 870.00,800.00,10.00"/>
    <junction id="N3" type="dead_end" x="1620.00" y="800.00" z="8.00" incLanes="J3_N3_0" intLanes="" shape="1620.00,800.00,8.00 1623.20,800.00,8.00 1620.00,800.00,8.00"/>
    <junction id="N4" type="dead_end" x="2010.00" y="800.00" z="14.00" incLanes="J4_N4_0" intLanes="" shape="2010.00,800.00,14.00 2013.20,800.00,14.00 2010.00,800.00,14.00"/>
    <junction id="N5" type="dead_end" x="2640.00" y="800.00" z="6.00" incLanes="J5_N5_0" intLanes="" shape="2640.00,800.00,6.00 2643.20,800.00,6.00 2640.00,800.00,6.00"/>
    <junction id="N6" type="dead_end" x="3060.00" y="800.00" z="2.00" incLanes="J6_N6_0" intLanes="" shape="3060.00,800.00,2.00 3063.20,800.00,2.00 3060.00,800.00,2.00"/>
    <junction id="N7" type="dead_end" x="3810.00" y="800.00" z="9.00" incLanes="J7_N7_0" intLanes="" shape="3810.00,800.00,9.00 3813.20,800.00,9.00 3810.00,800.00,9.00"/>
    <junction id="N8" type="dead_end" x="4300.00" y="800.00" z="12.00" incLanes="J8_N8_0" intLanes="" shape="4300.00,800.00,12.00 4303.20,800.00,12.00 4300.00,800.00,12.00"/>
    <junction id="S1" type="dead_end" x="450.00" y="0.00" z="4.00" incLanes="J1_S1_0" intLanes="" shape="450.00,0.00,4.00 446.80,0.00,4.00 450.00,0.00,4.00"/>
    <junction id="S2" type="dead_end" x="870.00" y="0.00" z="10.00" incLanes="J2_S2_0" intLanes="" shape="870.00,0.00,10.00 866.80,0.00,10.00 870.00,0.00,10.00"/>
    <junction id="S3" type="dead_end" x="1620.00" y="0.00" z="8.00" incLanes="J3_S3_0" intLanes="" shape="1620.00,0.00,8.00 1616.80,0.00,8.00 1620.00,0.00,8.00"/>
    <junction id="S4" type="dead_end" x="2010.00" y="0.00" z="14.00" incLanes="J4_S4_0" intLanes="" shape="2010.00,0.00,14.00 2006.80,0.00,14.00 2010.00,0.00,14.00"/>
    <junction id="S5" type="dead_end" x="2640.00" y="0.00" z="6.00" incLanes="J5_S5_0" intLanes="" shape="2640.00,0.00,6.00 2636.80,0.00,6.00 2640.00,0.00,6.00"/>
    <junction id="S6" type="dead_end" x="3060.00" y="0.00" z="2.00" incLanes="J6_S6_0" intLanes="" shape="3060.00,0.00,2.00 3056.80,0.00,2.00 3060.00,0.00,2.00"/>
    <junction id="S7" type="dead_end" x="3810.00" y="0.00" z="9.00" incLanes="J7_S7_0" intLanes="" shape="3810.00,0.00,9.00 3806.80,0.00,9.00 3810.00,0.00,9.00"/>
    <junction id="S8" type="dead_end" x="4300.00" y="0.00" z="12.00" incLanes="J8_S8_0" intLanes="" shape="4300.00,0.00,12.00 4296.80,0.00,12.00 4300.00,0.00,12.00"/>
    <junction id="W" type="dead_end" x="0.00" y="400.00" incLanes="J1_W_0 J1_W_1" intLanes="" shape="0.00,396.80 0.00,406.40 0.00,400.00"/>
    <junction id="W_J1.-60" type="priority" x="390.00" y="400.00" z="3.47" incLanes="W_J1_0 W_J1_1" intLanes=":W_J1.-60_0_0 :W_J1.-60_0_1 :W_J1.-60_0_2" shape="394.00,400.00,3.47 394.00,390.40,3.47 386.00,390.40,3.47 386.00,396.80,3.47 389.03,397.63,3.47 390.97,399.17,3.47 392.21,399.76,3.47">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>

    <junction id=":J1_14_0" type="internal" x="448.75" y="408.43" z="4.02" incLanes=":J1_2_0 S1_J1_0" intLanes=":J1_4_0 :J1_4_1 :J1_6_0 :J1_7_0 :J1_8_0 :J1_11_0 :J1_11_1 :J1_13_0"/>
    <junction id=":J1_15_0" type="internal" x="451.05" y="398.27" z="4.06" incLanes=":J1_6_0 W_J1.-60_0 W_J1.-60_1" intLanes=":J1_1_0 :J1_2_0 :J1_8_0 :J1_9_0 :J1_10_0 :J1_11_0 :J1_11_1"/>
    <junction id=":J1_16_0" type="internal" x="451.25" y="390.68" z="3.99" incLanes=":J1_9_0 N1_J1_0" intLanes=":J1_0_0 :J1_1_0 :J1_4_0 :J1_4_1 :J1_6_0 :J1_11_0 :J1_11_1 :J1_13_0"/>
    <junction id=":J1_17_0" type="internal" x="445.40" y="399.04" z="3.95" incLanes=":J1_13_0 J2_J1.-60_0 J2_J1.-60_1" intLanes=":J1_1_0 :J1_2_0 :J1_3_0 :J1_4_0 :J1_4_1 :J1_8_0 :J1_9_0"/>
    <junction id=":J2_14_0" type="internal" x="869.08" y="408.47" z="10.00" incLanes=":J2_2_0 S2_J2_0" intLanes=":J2_4_0 :J2_4_1 :J2_6_0 :J2_7_0 :J2_8_0 :J2_11_0 :J2_11_1 :J2_13_0"/>
    <junction id=":J2_15_0" type="internal" x="871.05" y="398.27" z="9.99" incLanes=":J2_6_0 J1_J2.-60_0 J1_J2.-60_1" intLanes=":J2_1_0 :J2_2_0 :J2_8_0 :J2_9_0 :J2_10_0 :J2_11_0 :J2_11_1"/>
    <junction id=":J2_16_0" type="internal" x="870.92" y="391.53" z="9.98" incLanes=":J2_9_0 N2_J2_0" intLanes=":J2_0_0 :J2_1_0 :J2_4_0 :J2_4_1 :J2_6_0 :J2_11_0 :J2_11_1 :J2_13_0"/>
    <junction id=":J2_17_0" type="internal" x="868.95" y="401.73" z="9.94" incLanes=":J2_13_0 J3_J2.-60_0 J3_J2.-60_1" intLanes=":J2_1_0 :J2_2_0 :J2_3_0 :J2_4_0 :J2_4_1 :J2_8_0 :J2_9_0"/>
    <junction id=":J3_14_0" type="internal" x="1619.08" y="408.47" z="8.03" incLanes=":J3_2_0 S3_J3_0" intLanes=":J3_4_0 :J3_4_1 :J3_6_0 :J3_7_0 :J3_8_0 :J3_11_0 :J3_11_1 :J3_13_0"/>
    <junction id=":J3_15_0" type="internal" x="1621.05" y="398.27" z="8.07" incLanes=":J3_6_0 J2_J3.-60_0 J2_J3.-60_1" intLanes=":J3_1_0 :J3_2_0 :J3_8_0 :J3_9_0 :J3_10_0 :J3_11_0 :J3_11_1"/>
    <junction id=":J3_16_0" type="internal" x="1620.92" y="391.53" z="8.00" incLanes=":J3_9_0 N3_J3_0" intLanes=":J3_0_0 :J3_1_0 :J3_4_0 :J3_4_1 :J3_6_0 :J3_11_0 :J3_11_1 :J3_13_0"/>
    <junction id=":J3_17_0" type="internal" x="1618.95" y="401.73" z="8.01" incLanes=":J3_13_0 J4_J3.-60_0 J4_J3.-60_1" intLanes=":J3_1_0 :J3_2_0 :J3_3_0 :J3_4_0 :J3_4_1 :J3_8_0 :J3_9_0"/>
    <junction id=":J4_14_0" type="internal" x="2009.08" y="408.47" z="13.98" incLanes=":J4_2_0 S4_J4_0" intLanes=":J4_4_0 :J4_4_1 :J4_6_0 :J4_7_0 :J4_8_0 :J4_11_0 :J4_11_1 :J4_13_0"/>
    <junction id=":J4_15_0" type="internal" x="2011.05" y="398.27" z="13.94" incLanes=":J4_6_0 J3_J4.-60_0 J3_J4.-60_1" intLanes=":J4_1_0 :J4_2_0 :J4_8_0 :J4_9_0 :J4_10_0 :J4_11_0 :J4_11_1"/>
    <junction id=":J4_16_0" type="internal" x="2010.92" y="391.53" z="13.97" incLanes=":J4_9_0 N4_J4_0" intLanes=":J4_0_0 :J4_1_0 :J4_4_0 :J4_4_1 :J4_6_0 :J4_11_0 :J4_11_1 :J4_13_0"/>
    <junction id=":J4_17_0" type="internal" x="2008.95" y="401.73" z="13.93" incLanes=":J4_13_0 J5_J4.-60_0 J5_J4.-60_1" intLanes=":J4_1_0 :J4_2_0 :J4_3_0 :J4_4_0 :J4_4_1 :J4_8_0 :J4_9_0"/>
    <junction id=":J5_14_0" type="internal" x="2639.08" y="408.47" z="5.98" incLanes=":J5_2_0 S5_J5_0" intLanes=":J5_4_0 :J5_4_1 :J5_6_0 :J5_7_0 :J5_8_0 :J5_11_0 :J5_11_1 :J5_13_0"/>
    <junction id=":J5_15_0" type="internal" x="2641.05" y="398.27" z="5.96" incLanes=":J5_6_0 J4_J5.-60_0 J4_J5.-60_1" intLanes=":J5_1_0 :J5_2_0 :J5_8_0 :J5_9_0 :J5_10_0 :J5_11_0 :J5_11_1"/>
    <junction id=":J5_16_0" type="internal" x="2640.92" y="391.53" z="6.02" incLanes=":J5_9_0 N5_J5_0" intLanes=":J5_0_0 :J5_1_0 :J5_4_0 :J5_4_1 :J5_6_0 :J5_11_0 :J5_11_1 :J5_13_0"/>
    <junction id=":J5_17_0" type="internal" x="2638.95" y="401.73" z="6.06" incLanes=":J5_13_0 J6_J5.-60_0 J6_J5.-60_1" intLanes=":J5_1_0 :J5_2_0 :J5_3_0 :J5_4_0 :J5_4_1 :J5_8_0 :J5_9_0"/>
    <junction id=":J6_14_0" type="internal" x="3059.08" y="408.47" z="2.02" incLanes=":J6_2_0 S6_J6_0" intLanes=":J6_4_0 :J6_4_1 :J6_6_0 :J6_7_0 :J6_8_0 :J6_11_0 :J6_11_1 :J6_13_0"/>
    <junction id=":J6_15_0" type="internal" x="3061.05" y="398.27" z="2.04" incLanes=":J6_6_0 J5_J6.-60_0 J5_J6.-60_1" intLanes=":J6_1_0 :J6_2_0 :J6_8_0 :J6_9_0 :J6_10_0 :J6_11_0 :J6_11_1"/>
    <junction id=":J6_16_0" type="internal" x="3060.92" y="391.53" z="2.02" incLanes=":J6_9_0 N6_J6_0" intLanes=":J6_0_0 :J6_1_0 :J6_4_0 :J6_4_1 :J6_6_0 :J6_11_0 :J6_11_1 :J6_13_0"/>
    <junction id=":J6_17_0" type="internal" x="3058.95" y="401.73" z="2.04" incLanes=":J6_13_0 J7_J6.-60_0 J7_J6.-60_1" intLanes=":J6_1_0 :J6_2_0 :J6_3_0 :J6_4_0 :J6_4_1 :J6_8_0 :J6_9_0"/>
    <junction id=":J7_14_0" type="internal" x="3809.08" y="408.47" z="9.01" incLanes=":J7_2_0 S7_J7_0" intLanes=":J7_4_0 :J7_4_1 :J7_6_0 :J7_7_0 :J7_8_0 :J7_11_0 :J7_11_1 :J7_13_0"/>
    <junction id=":J7_15_0" type="internal" x="3811.05" y="398.27" z="9.03" incLanes=":J7_6_0 J6_J7.-60_0 J6_J7.-60_1" intLanes=":J7_1_0 :J7_2_0 :J7_8_0 :J7_9_0 :J7_10_0 :J7_11_0 :J7_11_1"/>
    <junction id=":J7_16_0" type="internal" x="3810.92" y="391.53" z="8.98" incLanes=":J7_9_0 N7_J7_0" intLanes=":J7_0_0 :J7_1_0 :J7_4_0 :J7_4_1 :J7_6_0 :J7_11_0 :J7_11_1 :J7_13_0"/>
    <junction id=":J7_17_0" type="internal" x="3808.95" y="401.73" z="8.96" incLanes=":J7_13_0 J8_J7.-60_0 J8_J7.-60_1" intLanes=":J7_1_0 :J7_2_0 :J7_3_0 :J7_4_0 :J7_4_1 :J7_8_0 :J7_9_0"/>
    <junction id=":J8_14_0" type="internal" x="4298.75" y="409.32" z="11.99" incLanes=":J8_2_0 S8_J8_0" intLanes=":J8_4_0 :J8_4_1 :J8_6_0 :J8_7_0 :J8_8_0 :J8_11_0 :J8_11_1 :J8_13_0"/>
    <junction id=":J8_15_0" type="internal" x="4304.60" y="400.96" z="11.97" incLanes=":J8_6_0 J7_J8.-60_0 J7_J8.-60_1" intLanes=":J8_1_0 :J8_2_0 :J8_8_0 :J8_9_0 :J8_10_0 :J8_11_0 :J8_11_1"/>
    <junction id=":J8_16_0" type="internal" x="4301.25" y="391.57" z="11.99" incLanes=":J8_9_0 N8_J8_0" intLanes=":J8_0_0 :J8_1_0 :J8_4_0 :J8_4_1 :J8_6_0 :J8_11_0 :J8_11_1 :J8_13_0"/>
    <junction id=":J8_17_0" type="internal" x="4298.95" y="401.73" z="11.97" incLanes=":J8_13_0 E_J8.-60_0 E_J8.-60_1" intLanes=":J8_1_0 :J8_2_0 :J8_3_0 :J8_4_0 :J8_4_1 :J8_8_0 :J8_9_0"/>

    <connection from="E_J8" to="E_J8.-60" fromLane="0" toLane="0" via=":E_J8.-60_0_0" dir="s" state="M"/>
    <connection from="E_J8" to="E_J8.-60" fromLane="1" toLane="1" via=":E_J8.-60_0_1" dir="s" state="M"/>
    <connection from="E_J8" to="E_J8.-60" fromLane="1" toLane="2" via=":E_J8.-60_0_2" dir="s" state="M"/>
    <connection from="E_J8.-60" to="J8_N8" fromLane="0" toLane="0" via=":J8_3_0" tl="J8" linkIndex="3" dir="r" state="O"/>
    <connection from="E_J8.-60" to="J8_J7" fromLane="0" toLane="0" via=":J8_4_0" tl="J8" linkIndex="4" dir="s" state="O"/>
    <connection from="E_J8.-60" to="J8_J7" fromLane="1" toLane="1" via=":J8_4_1" tl="J8" linkIndex="5" dir="s" state="O"/>
    <connection from="E_J8.-60" to="J8_S8" fromLane="2" toLane="0" via=":J8_6_0" tl="J8" linkIndex="6" dir="l" state="o"/>
    <connection from="J1_J2" to="J1_J2.-60" fromLane="0" toLane="0" via=":J1_J2.-60_0_0" dir="s" state="M"/>
    <connection from="J1_J2" to="J1_J2.-60" fromLane="1" toLane="1" via=":J1_J2.-60_0_1" dir="s" state="M"/>
    <connection from="J1_J2" to="J1_J2.-60" fromLane="1" toLane="2" via=":J1_J2.-60_0_2" dir="s" state="M"/>
    <connection from="J1_J2.-60" to="J2_S2" fromLane="0" toLane="0" via=":J2_10_0" tl="J2" linkIndex="10" dir="r" state="O"/>
    <connection from="J1_J2.-60" to="J2_J3" fromLane="0" toLane="0" via=":J2_11_0" tl="J2" linkIndex="11" dir="s" state="O"/>
    <connection from="J1_J2.-60" to="J2_J3" fromLane="1" toLane="1" via=":J2_11_1" tl="J2" linkIndex="12" dir="s" state="O"/>
    <connection from="J1_J2.-60" to="J2_N2" fromLane="2" toLane="0" via=":J2_13_0" tl="J2" linkIndex="13" dir="l" state="o"/>
    <connection from="J2_J1" to="J2_J1.-60" fromLane="0" toLane="0" via=":J2_J1.-60_0_0" dir="s" state="M"/>
    <connection from="J2_J1" to="J2_J1.-60" fromLane="1" toLane="1" via=":J2_J1.-60_0_1" dir="s" state="M"/>
    <connection from="J2_J1" to="J2_J1.-60" fromLane="1" toLane="2" via=":J2_J1.-60_0_2" dir="s" state="M"/>
    <connection from="J2_J1.-60" to="J1_N1" fromLane="0" toLane="0" via=":J1_3_0" tl="J1" linkIndex="3" dir="r" state="O"/>
    <connection from="J2_J1.-60" to="J1_W" fromLane="0" toLane="0" via=":J1_4_0" tl="J1" linkIndex="4" dir="s" state="O"/>
    <connection from="J2_J1.-60" to="J1_W" fromLane="1" toLane="1" via=":J1_4_1" tl="J1" linkIndex="5" dir="s" state="O"/>
    <connection from="J2_J1.-60" to="J1_S1" fromLane="2" toLane="0" via=":J1_6_0" tl="J1" linkIndex="6" dir="l" state="o"/>
    <connection from="J2_J3" to="J2_J3.-60" fromLane="0" toLane="0" via=":J2_J3.-60_0_0" dir="s" state="M"/>
    <connection from="J2_J3" to="J2_J3.-60" fromLane="1" toLane="1" via=":J2_J3.-60_0_1" dir="s" state="M"/>
    <connection from="J2_J3" to="J2_J3.-60" fromLane="1" toLane="2" via=":J2_J3.-60_0_2" dir="s" state="M"/>
    <connection from="J2_J3.-60" to="J3_S3" fromLane="0" toLane="0" via=":J3_10_0" tl="J3" linkIndex="10" dir="r" state="O"/>
    <connection from="J2_J3.-60" to="J3_J4" fromLane="0" toLane="0" via=":J3_11_0" tl="J3" linkIndex="11" dir="s" state="O"/>
    <connection from="J2_J3.-60" to="J3_J4" fromLane="1" toLane="1" via=":J3_11_1" tl="J3" linkIndex="12" dir="s" state="O"/>
    <connection from="J2_J3.-60" to="J3_N3" fromLane="2" toLane="0" via=":J3_13_0" tl="J3" linkIndex="13" dir="l" state="o"/>
    <connection from="J3_J2" to="J3_J2.-60" fromLane="0" toLane="0" via=":J3_J2.-60_0_0" dir="s" state="M"/>
    <connection from="J3_J2" to="J3_J2.-60" fromLane="1" toLane="1" via=":J3_J2.-60_0_1" dir="s" state="M"/>
    <connection from="J3_J2" to="J3_J2.-60" fromLane="1" toLane="2" via=":J3_J2.-60_0_2" dir="s" state="M"/>
    <connection from="J3_J2.-60" to="J2_N2" fromLane="0" toLane="0" via=":J2_3_0" tl="J2" linkIndex="3" dir="r" state="O"/>
    <connection from="J3_J2.-60" to="J2_J1" fromLane="0" toLane="0" via=":J2_4_0" tl="J2" linkIndex="4" dir="s" state="O"/>
    <connection from="J3_J2.-60" to="J2_J1" fromLane="1" toLane="1" via=":J2_4_1" tl="J2" linkIndex="5" dir="s" state="O"/>
    <connection from="J3_J2.-60" to="J2_S2" fromLane="2" toLane="0" via=":J2_6_0" tl="J2" linkIndex="6" dir="l" state="o"/>
    <connection from="J3_J4" to="J3_J4.-60" fromLane="0" toLane="0" via=":J3_J4.-60_0_0" dir="s" state="M"/>
    <connection from="J3_J4" to="J3_J4.-60" fromLane="1" toLane="1" via=":J3_J4.-60_0_1" dir="s" state="M"/>
    <connection from="J3_J4" to="J3_J4.-60" fromLane="1" toLane="2" via=":J3_J4.-60_0_2" dir="s" state="M"/>
    <connection from="J3_J4.-60" to="J4_S4" fromLane="0" toLane="0" via=":J4_10_0" tl="J4" linkIndex="10" dir="r" state="O"/>
    <connection from="J3_J4.-60" to="J4_J5" fromLane="0" toLane="0" via=":J4_11_0" tl="J4" linkIndex="11" dir="s" state="O"/>
    <connection from="J3_J4.-60" to="J4_J5" fromLane="1" toLane="1" via=":J4_11_1" tl="J4" linkIndex="12" dir="s" state="O"/>
    <connection from="J3_J4.-60" to="J4_N4" fromLane="2" toLane="0" via=":J4_13_0" tl="J4" linkIndex="13" dir="l" state="o"/>
    <connection from="J4_J3" to="J4_J3.-60" fromLane="0" toLane="0" via=":J4_J3.-60_0_0" dir="s" state="M"/>
    <connection from="J4_J3" to="J4_J3.-60" fromLane="1" toLane="1" via=":J4_J3.-60_0_1" dir="s" state="M"/>
    <connection from="J4_J3" to="J4_J3.-60" fromLane="1" toLane="2" via=":J4_J3.-60_0_2" dir="s" state="M"/>
    <connection from="J4_J3.-60" to="J3_N3" fromLane="0" toLane="0" via=":J3_3_0" tl="J3" linkIndex="3" dir="r" state="O"/>
    <connection from="J4_J3.-60" to="J3_J2" fromLane="0" toLane="0" via=":J3_4_0" tl="J3" linkIndex="4" dir="s" state="O"/>
    <connection from="J4_J3.-60" to="J3_J2" fromLane="1" toLane="1" via=":J3_4_1" tl="J3" linkIndex="5" dir="s" state="O"/>
    <connection from="J4_J3.-60" to="J3_S3" fromLane="2" toLane="0" via=":J3_6_0" tl="J3" linkIndex="6" dir="l" state="o"/>
    <connection from="J4_J5" to="J4_J5.-60" fromLane="0" toLane="0" via=":J4_J5.-60_0_0" dir="s" state="M"/>
    <connection from="J4_J5" to="J4_J5.-60" fromLane="1" toLane="1" via=":J4_J5.-60_0_1" dir="s" state="M"/>
    <connection from="J4_J5" to="J4_J5.-60" fromLane="1" toLane="2" via=":J4_J5.-60_0_2" dir="s" state="M"/>
    <connection from="J4_J5.-60" to="J5_S5" fromLane="0" toLane="0" via=":J5_10_0" tl="J5" linkIndex="10" dir="r" state="O"/>
    <connection from="J4_J5.-60" to="J5_J6" fromLane="0" toLane="0" via=":J5_11_0" tl="J5" linkIndex="11" dir="s" state="O"/>
    <connection from="J4_J5.-60" to="J5_J6" fromLane="1" toLane="1" via=":J5_11_1" tl="J5" linkIndex="12" dir="s" state="O"/>
    <connection from="J4_J5.-60" to="J5_N5" fromLane="2" toLane="0" via=":J5_13_0" tl="J5" linkIndex="13" dir="l" state="o"/>
    <connection from="J5_J4" to="J5_J4.-60" fromLane="0" toLane="0" via=":J5_J4.-60_0_0" dir="s" state="M"/>
    <connection from="J5_J4" to="J5_J4.-60" fromLane="1" toLane="1" via=":J5_J4.-60_0_1" dir="s" state="M"/>
    <connection from="J5_J4" to="J5_J4.-60" fromLane="1" toLane="2" via=":J5_J4.-60_0_2" dir="s" state="M"/>
    <connection from="J5_J4.-60" to="J4_N4" fromLane="0" toLane="0" via=":J4_3_0" tl="J4" linkIndex="3" dir="r" state="O"/>
    <connection from="J5_J4.-60" to="J4_J3" fromLane="0" toLane="0" via=":J4_4_0" tl="J4" linkIndex="4" dir="s" state="O"/>
    <connection from="J5_J4.-60" to="J4_J3" fromLane="1" toLane="1" via=":J4_4_1" tl="J4" linkIndex="5" dir="s" state="O"/>
    <connection from="J5_J4.-60" to="J4_S4" fromLane="2" toLane="0" via=":J4_6_0" tl="J4" linkIndex="6" dir="l" state="o"/>
    <connection from="J5_J6" to="J5_J6.-60" fromLane="0" toLane="0" via=":J5_J6.-60_0_0" dir="s" state="M"/>
    <connection from="J5_J6" to="J5_J6.-60" fromLane="1" toLane="1" via=":J5_J6.-60_0_1" dir="s" state="M"/>
    <connection from="J5_J6" to="J5_J6.-60" fromLane="1" toLane="2" via=":J5_J6.-60_0_2" dir="s" state="M"/>
    <connection from="J5_J6.-60" to="J6_S6" fromLane="0" toLane="0" via=":J6_10_0" tl="J6" linkIndex="10" dir="r" state="O"/>
    <connection from="J5_J6.-60" to="J6_J7" fromLane="0" toLane="0" via=":J6_11_0" tl="J6" linkIndex="11" dir="s" state="O"/>
    <connection from="J5_J6.-60" to="J6_J7" fromLane="1" toLane="1" via=":J6_11_1" tl="J6" linkIndex="12" dir="s" state="O"/>
    <connection from="J5_J6.-60" to="J6_N6" fromLane="2" toLane="0" via=":J6_13_0" tl="J6" linkIndex="13" dir="l" state="o"/>
    <connection from="J6_J5" to="J6_J5.-60" fromLane="0" toLane="0" via=":J6_J5.-60_0_0" dir="s" state="M"/>
    <connection from="J6_J5" to="J6_J5.-60" fromLane="1" toLane="1" via=":J6_J5.-60_0_1" dir="s" state="M"/>
    <connection from="J6_J5" to="J6_J5.-60" fromLane="1" toLane="2" via=":J6_J5.-60_0_2" dir="s" state="M"/>
    <connection from="J6_J5.-60" to="J5_N5" fromLane="0" toLane="0" via=":J5_3_0" tl="J5" linkIndex="3" dir="r" state="O"/>
    <connection from="J6_J5.-60" to="J5_J4" fromLane="0" toLane="0" via=":J5_4_0" tl="J5" linkIndex="4" dir="s" state="O"/>
    <connection from="J6_J5.-60" to="J5_J4" fromLane="1" toLane="1" via=":J5_4_1" tl="J5" linkIndex="5" dir="s" state="O"/>
    <connection from="J6_J5.-60" to="J5_S5" fromLane="2" toLane="0" via=":J5_6_0" tl="J5" linkIndex="6" dir="l" state="o"/>
    <connection from="J6_J7" to="J6_J7.-60" fromLane="0" toLane="0" via=":J6_J7.-60_0_0" dir="s" state="M"/>
    <connection from="J6_J7" to="J6_J7.-60" fromLane="1" toLane="1" via=":J6_J7.-60_0_1" dir="s" state="M"/>
    <connection from="J6_J7" to="J6_J7.-60" fromLane="1" toLane="2" via=":J6_J7.-60_0_2" dir="s" state="M"/>
    <connection from="J6_J7.-60" to="J7_S7" fromLane="0" toLane="0" via=":J7_10_0" tl="J7" linkIndex="10" dir="r" state="O"/>
    <connection from="J6_J7.-60" to="J7_J8" fromLane="0" toLane="0" via=":J7_11_0" tl="J7" linkIndex="11" dir="s" state="O"/>
    <connection from="J6_J7.-60" to="J7_J8" fromLane="1" toLane="1" via=":J7_11_1" tl="J7" linkIndex="12" dir="s" state="O"/>
    <connection from="J6_J7.-60" to="J7_N7" fromLane="2" toLane="0" via=":J7_13_0" tl="J7" linkIndex="13" dir="l" state="o"/>
    <connection from="J7_J6" to="J7_J6.-60" fromLane="0" toLane="0" via=":J7_J6.-60_0_0" dir="s" state="M"/>
    <connection from="J7_J6" to="J7_J6.-60" fromLane="1" toLane="1" via=":J7_J6.-60_0_1" dir="s" state="M"/>
    <connection from="J7_J6" to="J7_J6.-60" fromLane="1" toLane="2" via=":J7_J6.-60_0_2" dir="s" state="M"/>
    <connection from="J7_J6.-60" to="J6_N6" fromLane="0" toLane="0" via=":J6_3_0" tl="J6" linkIndex="3" dir="r" state="O"/>
    <connection from="J7_J6.-60" to="J6_J5" fromLane="0" toLane="0" via=":J6_4_0" tl="J6" linkIndex="4" dir="s" state="O"/>
    <connection from="J7_J6.-60" to="J6_J5" fromLane="1" toLane="1" via=":J6_4_1" tl="J6" linkIndex="5" dir="s" state="O"/>
    <connection from="J7_J6.-60" to="J6_S6" fromLane="2" toLane="0" via=":J6_6_0" tl="J6" linkIndex="6" dir="l" state="o"/>
    <connection from="J7_J8" to="J7_J8.-60" fromLane="0" toLane="0" via=":J7_J8.-60_0_0" dir="s" state="M"/>
    <connection from="J7_J8" to="J7_J8.-60" fromLane="1" toLane="1" via=":J7_J8.-60_0_1" dir="s" state="M"/>
    <connection from="J7_J8" to="J7_J8.-60" fromLane="1" toLane="2" via=":J7_J8.-60_0_2" dir="s" state="M"/>
    <connection from="J7_J8.-60" to="J8_S8" fromLane="0" toLane="0" via=":J8_10_0" tl="J8" linkIndex="10" dir="r" state="O"/>
    <connection from="J7_J8.-60" to="J8_E" fromLane="0" toLane="0" via=":J8_11_0" tl="J8" linkIndex="11" dir="s" state="O"/>
    <connection from="J7_J8.-60" to="J8_E" fromLane="1" toLane="1" via=":J8_11_1" tl="J8" linkIndex="12" dir="s" state="O"/>
    <connection from="J7_J8.-60" to="J8_N8" fromLane="2" toLane="0" via=":J8_13_0" tl="J8" linkIndex="13" dir="l" state="o"/>
    <connection from="J8_J7" to="J8_J7.-60" fromLane="0" toLane="0" via=":J8_J7.-60_0_0" dir="s" state="M"/>
    <connection from="J8_J7" to="J8_J7.-60" fromLane="1" toLane="1" via=":J8_J7.-60_0_1" dir="s" state="M"/>
    <connection from="J8_J7" to="J8_J7.-60" fromLane="1" toLane="2" via=":J8_J7.-60_0_2" dir="s" state="M"/>
    <connection from="J8_J7.-60" to="J7_N7" fromLane="0" toLane="0" via=":J7_3_0" tl="J7" linkIndex="3" dir="r" state="O"/>
    <connection from="J8_J7.-60" to="J7_J6" fromLane="0" toLane="0" via=":J7_4_0" tl="J7" linkIndex="4" dir="s" state="O"/>
    <connection from="J8_J7.-60" to="J7_J6" fromLane="1" toLane="1" via=":J7_4_1" tl="J7" linkIndex="5" dir="s" state="O"/>
    <connection from="J8_J7.-60" to="J7_S7" fromLane="2" toLane="0" via=":J7_6_0" tl="J7" linkIndex="6" dir="l" state="o"/>
    <connection from="N1_J1" to="J1_W" fromLane="0" toLane="0" via=":J1_0_0" tl="J1" linkIndex="0" dir="r" state="o"/>
    <connection from="N1_J1" to="J1_S1" fromLane="0" toLane="0" via=":J1_1_0" tl="J1" linkIndex="1" dir="s" state="o"/>
    <connection from="N1_J1" to="J1_J2" fromLane="0" toLane="1" via=":J1_2_0" tl="J1" linkIndex="2" dir="l" state="o"/>
    <connection from="N2_J2" to="J2_J1" fromLane="0" toLane="0" via=":J2_0_0" tl="J2" linkIndex="0" dir="r" state="o"/>
    <connection from="N2_J2" to="J2_S2" fromLane="0" toLane="0" via=":J2_1_0" tl="J2" linkIndex="1" dir="s" state="o"/>
    <connection from="N2_J2" to="J2_J3" fromLane="0" toLane="1" via=":J2_2_0" tl="J2" linkIndex="2" dir="l" state="o"/>
    <connection from="N3_J3" to="J3_J2" fromLane="0" toLane="0" via=":J3_0_0" tl="J3" linkIndex="0" dir="r" state="o"/>
    <connection from="N3_J3" to="J3_S3" fromLane="0" toLane="0" via=":J3_1_0" tl="J3" linkIndex="1" dir="s" state="o"/>
    <connection from="N3_J3" to="J3_J4" fromLane="0" toLane="1" via=":J3_2_0" tl="J3" linkIndex="2" dir="l" state="o"/>
    <connection from="N4_J4" to="J4_J3" fromLane="0" toLane="0" via=":J4_0_0" tl="J4" linkIndex="0" dir="r" state="o"/>
    <connection from="N4_J4" to="J4_S4" fromLane="0" toLane="0" via=":J4_1_0" tl="J4" linkIndex="1" dir="s" state="o"/>
    <connection from="N4_J4" to="J4_J5" fromLane="0" toLane="1" via=":J4_2_0" tl="J4" linkIndex="2" dir="l" state="o"/>
    <connection from="N5_J5" to="J5_J4" fromLane="0" toLane="0" via=":J5_0_0" tl="J5" linkIndex="0" dir="r" state="o"/>
    <connection from="N5_J5" to="J5_S5" fromLane="0" toLane="0" via=":J5_1_0" tl="J5" linkIndex="1" dir="s" state="o"/>
    <connection from="N5_J5" to="J5_J6" fromLane="0" toLane="1" via=":J5_2_0" tl="J5" linkIndex="2" dir="l" state="o"/>
    <connection from="N6_J6" to="J6_J5" fromLane="0" toLane="0" via=":J6_0_0" tl="J6" linkIndex="0" dir="r" state="o"/>
    <connection from="N6_J6" to="J6_S6" fromLane="0" toLane="0" via=":J6_1_0" tl="J6" linkIndex="1" dir="s" state="o"/>
    <connection from="N6_J6" to="J6_J7" fromLane="0" toLane="1" via=":J6_2_0" tl="J6" linkIndex="2" dir="l" state="o"/>
    <connection from="N7_J7" to="J7_J6" fromLane="0" toLane="0" via=":J7_0_0" tl="J7" linkIndex="0" dir="r" state="o"/>
    <connection from="N7_J7" to="J7_S7" fromLane="0" toLane="0" via=":J7_1_0" tl="J7" linkIndex="1" dir="s" state="o"/>
    <connection from="N7_J7" to="J7_J8" fromLane="0" toLane="1" via=":J7_2_0" tl="J7" linkIndex="2" dir="l" state="o"/>
    <connection from="N8_J8" to="J8_J7" fromLane="0" toLane="0" via=":J8_0_0" tl="J8" linkIndex="0" dir="r" state="o"/>
    <connection from="N8_J8" to="J8_S8" fromLane="0" toLane="0" via=":J8_1_0" tl="J8" linkIndex="1" dir="s" state="o"/>
    <connection from="N8_J8" to="J8_E" fromLane="0" toLane="1" via=":J8_2_0" tl="J8" linkIndex="2" dir="l" state="o"/>
    <connection from="S1_J1" to="J1_J2" fromLane="0" toLane="0" via=":J1_7_0" tl="J1" linkIndex="7" dir="r" state="o"/>
    <connection from="S1_J1" to="J1_N1" fromLane="0" toLane="0" via=":J1_8_0" tl="J1" linkIndex="8" dir="s" state="o"/>
    <connection from="S1_J1" to="J1_W" fromLane="0" toLane="1" via=":J1_9_0" tl="J1" linkIndex="9" dir="l" state="o"/>
    <connection from="S2_J2" to="J2_J3" fromLane="0" toLane="0" via=":J2_7_0" tl="J2" linkIndex="7" dir="r" state="o"/>
    <connection from="S2_J2" to="J2_N2" fromLane="0" toLane="0" via=":J2_8_0" tl="J2" linkIndex="8" dir="s" state="o"/>
    <connection from="S2_J2" to="J2_J1" fromLane="0" toLane="1" via=":J2_9_0" tl="J2" linkIndex="9" dir="l" state="o"/>
    <connection from="S3_J3" to="J3_J4" fromLane="0" toLane="0" via=":J3_7_0" tl="J3" linkIndex="7" dir="r" state="o"/>
    <connection from="S3_J3" to="J3_N3" fromLane="0" toLane="0" via=":J3_8_0" tl="J3" linkIndex="8" dir="s" state="o"/>
    <connection from="S3_J3" to="J3_J2" fromLane="0" toLane="1" via=":J3_9_0" tl="J3" linkIndex="9" dir="l" state="o"/>
    <connection from="S4_J4" to="J4_J5" fromLane="0" toLane="0" via=":J4_7_0" tl="J4" linkIndex="7" dir="r" state="o"/>
    <connection from="S4_J4" to="J4_N4" fromLane="0" toLane="0" via=":J4_8_0" tl="J4" linkIndex="8" dir="s" state="o"/>
    <connection from="S4_J4" to="J4_J3" fromLane="0" toLane="1" via=":J4_9_0" tl="J4" linkIndex="9" dir="l" state="o"/>
    <connection from="S5_J5" to="J5_J6" fromLane="0" toLane="0" via=":J5_7_0" tl="J5" linkIndex="7" dir="r" state="o"/>
    <connection from="S5_J5" to="J5_N5" fromLane="0" toLane="0" via=":J5_8_0" tl="J5" linkIndex="8" dir="s" state="o"/>
    <connection from="S5_J5" to="J5_J4" fromLane="0" toLane="1" via=":J5_9_0" tl="J5" linkIndex="9" dir="l" state="o"/>
    <connection from="S6_J6" to="J6_J7" fromLane="0" toLane="0" via=":J6_7_0" tl="J6" linkIndex="7" dir="r" state="o"/>
    <connection from="S6_J6" to="J6_N6" fromLane="0" toLane="0" via=":J6_8_0" tl="J6" linkIndex="8" dir="s" state="o"/>
    <connection from="S6_J6" to="J6_J5" fromLane="0" toLane="1" via=":J6_9_0" tl="J6" linkIndex="9" dir="l" state="o"/>
    <connection from="S7_J7" to="J7_J8" fromLane="0" toLane="0" via=":J7_7_0" tl="J7" linkIndex="7" dir="r" state="o"/>
    <connection from="S7_J7" to="J7_N7" fromLane="0" toLane="0" via=":J7_8_0" tl="J7" linkIndex="8" dir="s" state="o"/>
    <connection from="S7_J7" to="J7_J6" fromLane="0" toLane="1" via=":J7_9_0" tl="J7" linkIndex="9" dir="l" state="o"/>
    <connection from="S8_J8" to="J8_E" fromLane="0" toLane="0" via=":J8_7_0" tl="J8" linkIndex="7" dir="r" state="o"/>
    <connection from="S8_J8" to="J8_N8" fromLane="0" toLane="0" via=":J8_8_0" tl="J8" linkIndex="8" dir="s" state="o"/>
    <connection from="S8_J8" to="J8_J7" fromLane="0" toLane="1" via=":J8_9_0" tl="J8" linkIndex="9" dir="l" state="o"/>
    <connection from="W_J1" to="W_J1.-60" fromLane="0" toLane="0" via=":W_J1.-60_0_0" dir="s" state="M"/>
    <connection from="W_J1" to="W_J1.-60" fromLane="1" toLane="1" via=":W_J1.-60_0_1" dir="s" state="M"/>
    <connection from="W_J1" to="W_J1.-60" fromLane="1" toLane="2" via=":W_J1.-60_0_2" dir="s" state="M"/>
    <connection from="W_J1.-60" to="J1_S1" fromLane="0" toLane="0" via=":J1_10_0" tl="J1" linkIndex="10" dir="r" state="O"/>
    <connection from="W_J1.-60" to="J1_J2" fromLane="0" toLane="0" via=":J1_11_0" tl="J1" linkIndex="11" dir="s" state="O"/>
    <connection from="W_J1.-60" to="J1_J2" fromLane="1" toLane="1" via=":J1_11_1" tl="J1" linkIndex="12" dir="s" state="O"/>
    <connection from="W_J1.-60" to="J1_N1" fromLane="2" toLane="0" via=":J1_13_0" tl="J1" linkIndex="13" dir="l" state="o"/>

    <connection from=":E_J8.-60_0" to="E_J8.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_J8.-60_0" to="E_J8.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E_J8.-60_0" to="E_J8.-60" fromLane="2" toLane="2" dir="s" state="M"/>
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
    <connection from=":J2_2" to="J2_J3" fromLane="0" toLane="1" via=":J2_14_0" dir="l" state="m"/>
    <connection from=":J2_14" to="J2_J3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J2_3" to="J2_N2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_4" to="J2_J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4" to="J2_J1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_6" to="J2_S2" fromLane="0" toLane="0" via=":J2_15_0" dir="l" state="m"/>
    <connection from=":J2_15" to="J2_S2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J2_7" to="J2_J3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_8" to="J2_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_9" to="J2_J1" fromLane="0" toLane="1" via=":J2_16_0" dir="l" state="m"/>
    <connection from=":J2_16" to="J2_J1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J2_10" to="J2_S2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_11" to="J2_J3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_11" to="J2_J3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_13" to="J2_N2" fromLane="0" toLane="0" via=":J2_17_0" dir="l" state="m"/>
    <connection from=":J2_17" to="J2_N2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J2_J1.-60_0" to="J2_J1.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_J1.-60_0" to="J2_J1.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_J1.-60_0" to="J2_J1.-60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J2_J3.-60_0" to="J2_J3.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_J3.-60_0" to="J2_J3.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_J3.-60_0" to="J2_J3.-60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J3_0" to="J3_J2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J3_1" to="J3_S3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_2" to="J3_J4" fromLane="0" toLane="1" via=":J3_14_0" dir="l" state="m"/>
    <connection from=":J3_14" to="J3_J4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_3" to="J3_N3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J3_4" to="J3_J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_4" to="J3_J2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J3_6" to="J3_S3" fromLane="0" toLane="0" via=":J3_15_0" dir="l" state="m"/>
    <connection from=":J3_15" to="J3_S3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J3_7" to="J3_J4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J3_8" to="J3_N3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_9" to="J3_J2" fromLane="0" toLane="1" via=":J3_16_0" dir="l" state="m"/>
    <connection from=":J3_16" to="J3_J2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J3_10" to="J3_S3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J3_11" to="J3_J4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_11" to="J3_J4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J3_13" to="J3_N3" fromLane="0" toLane="0" via=":J3_17_0" dir="l" state="m"/>
    <connection from=":J3_17" to="J3_N3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J3_J2.-60_0" to="J3_J2.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_J2.-60_0" to="J3_J2.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J3_J2.-60_0" to="J3_J2.-60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J3_J4.-60_0" to="J3_J4.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J3_J4.-60_0" to="J3_J4.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J3_J4.-60_0" to="J3_J4.-60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J4_0" to="J4_J3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J4_1" to="J4_S4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_2" to="J4_J5" fromLane="0" toLane="1" via=":J4_14_0" dir="l" state="m"/>
    <connection from=":J4_14" to="J4_J5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J4_3" to="J4_N4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J4_4" to="J4_J3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_4" to="J4_J3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J4_6" to="J4_S4" fromLane="0" toLane="0" via=":J4_15_0" dir="l" state="m"/>
    <connection from=":J4_15" to="J4_S4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J4_7" to="J4_J5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J4_8" to="J4_N4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_9" to="J4_J3" fromLane="0" toLane="1" via=":J4_16_0" dir="l" state="m"/>
    <connection from=":J4_16" to="J4_J3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J4_10" to="J4_S4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J4_11" to="J4_J5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_11" to="J4_J5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J4_13" to="J4_N4" fromLane="0" toLane="0" via=":J4_17_0" dir="l" state="m"/>
    <connection from=":J4_17" to="J4_N4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J4_J3.-60_0" to="J4_J3.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_J3.-60_0" to="J4_J3.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J4_J3.-60_0" to="J4_J3.-60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J4_J5.-60_0" to="J4_J5.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J4_J5.-60_0" to="J4_J5.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J4_J5.-60_0" to="J4_J5.-60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J5_0" to="J5_J4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J5_1" to="J5_S5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_2" to="J5_J6" fromLane="0" toLane="1" via=":J5_14_0" dir="l" state="m"/>
    <connection from=":J5_14" to="J5_J6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J5_3" to="J5_N5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J5_4" to="J5_J4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_4" to="J5_J4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J5_6" to="J5_S5" fromLane="0" toLane="0" via=":J5_15_0" dir="l" state="m"/>
    <connection from=":J5_15" to="J5_S5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J5_7" to="J5_J6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J5_8" to="J5_N5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_9" to="J5_J4" fromLane="0" toLane="1" via=":J5_16_0" dir="l" state="m"/>
    <connection from=":J5_16" to="J5_J4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J5_10" to="J5_S5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J5_11" to="J5_J6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_11" to="J5_J6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J5_13" to="J5_N5" fromLane="0" toLane="0" via=":J5_17_0" dir="l" state="m"/>
    <connection from=":J5_17" to="J5_N5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J5_J4.-60_0" to="J5_J4.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_J4.-60_0" to="J5_J4.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J5_J4.-60_0" to="J5_J4.-60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J5_J6.-60_0" to="J5_J6.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J5_J6.-60_0" to="J5_J6.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J5_J6.-60_0" to="J5_J6.-60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J6_0" to="J6_J5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J6_1" to="J6_S6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_2" to="J6_J7" fromLane="0" toLane="1" via=":J6_14_0" dir="l" state="m"/>
    <connection from=":J6_14" to="J6_J7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J6_3" to="J6_N6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J6_4" to="J6_J5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_4" to="J6_J5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J6_6" to="J6_S6" fromLane="0" toLane="0" via=":J6_15_0" dir="l" state="m"/>
    <connection from=":J6_15" to="J6_S6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J6_7" to="J6_J7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J6_8" to="J6_N6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_9" to="J6_J5" fromLane="0" toLane="1" via=":J6_16_0" dir="l" state="m"/>
    <connection from=":J6_16" to="J6_J5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J6_10" to="J6_S6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J6_11" to="J6_J7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_11" to="J6_J7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J6_13" to="J6_N6" fromLane="0" toLane="0" via=":J6_17_0" dir="l" state="m"/>
    <connection from=":J6_17" to="J6_N6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J6_J5.-60_0" to="J6_J5.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_J5.-60_0" to="J6_J5.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J6_J5.-60_0" to="J6_J5.-60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J6_J7.-60_0" to="J6_J7.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J6_J7.-60_0" to="J6_J7.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J6_J7.-60_0" to="J6_J7.-60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J7_0" to="J7_J6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J7_1" to="J7_S7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J7_2" to="J7_J8" fromLane="0" toLane="1" via=":J7_14_0" dir="l" state="m"/>
    <connection from=":J7_14" to="J7_J8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J7_3" to="J7_N7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J7_4" to="J7_J6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J7_4" to="J7_J6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J7_6" to="J7_S7" fromLane="0" toLane="0" via=":J7_15_0" dir="l" state="m"/>
    <connection from=":J7_15" to="J7_S7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J7_7" to="J7_J8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J7_8" to="J7_N7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J7_9" to="J7_J6" fromLane="0" toLane="1" via=":J7_16_0" dir="l" state="m"/>
    <connection from=":J7_16" to="J7_J6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J7_10" to="J7_S7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J7_11" to="J7_J8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J7_11" to="J7_J8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J7_13" to="J7_N7" fromLane="0" toLane="0" via=":J7_17_0" dir="l" state="m"/>
    <connection from=":J7_17" to="J7_N7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J7_J6.-60_0" to="J7_J6.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J7_J6.-60_0" to="J7_J6.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J7_J6.-60_0" to="J7_J6.-60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J7_J8.-60_0" to="J7_J8.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J7_J8.-60_0" to="J7_J8.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J7_J8.-60_0" to="J7_J8.-60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J8_0" to="J8_J7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J8_1" to="J8_S8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J8_2" to="J8_E" fromLane="0" toLane="1" via=":J8_14_0" dir="l" state="m"/>
    <connection from=":J8_14" to="J8_E" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J8_3" to="J8_N8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J8_4" to="J8_J7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J8_4" to="J8_J7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J8_6" to="J8_S8" fromLane="0" toLane="0" via=":J8_15_0" dir="l" state="m"/>
    <connection from=":J8_15" to="J8_S8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J8_7" to="J8_E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J8_8" to="J8_N8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J8_9" to="J8_J7" fromLane="0" toLane="1" via=":J8_16_0" dir="l" state="m"/>
    <connection from=":J8_16" to="J8_J7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J8_10" to="J8_S8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J8_11" to="J8_E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J8_11" to="J8_E" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J8_13" to="J8_N8" fromLane="0" toLane="0" via=":J8_17_0" dir="l" state="m"/>
    <connection from=":J8_17" to="J8_N8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J8_J7.-60_0" to="J8_J7.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J8_J7.-60_0" to="J8_J7.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J8_J7.-60_0" to="J8_J7.-60" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":W_J1.-60_0" to="W_J1.-60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_J1.-60_0" to="W_J1.-60" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":W_J1.-60_0" to="W_J1.-60" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
