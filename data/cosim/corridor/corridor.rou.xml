<routes>

    <vType id="car" vClass="passenger" length="4.8" minGap="2.5" carFollowModel="EIDM"
           accel="2.0" decel="3.0" emergencyDecel="6.0" tau="1.0" delta="4" stepping="0.25" jerkmax="3.0"
           speedFactor="normc(0.97,0.05,0.85,1.0)" lcStrategic="1.0" lcCooperative="1.0"/>
    <vType id="lead" vClass="passenger" length="4.8" minGap="2.5" carFollowModel="EIDM"
           accel="2.0" decel="3.0" emergencyDecel="6.0" tau="1.0" delta="4" stepping="0.25" jerkmax="3.0"
           speedFactor="normc(0.97,0.04,0.88,1.0)" color="1,0,0"/>

    <flow id="main_eb" type="car" begin="0" end="3600" from="W_J1" to="J8_E" probability="0.18056" departLane="best" departSpeed="desired"/>
    <flow id="main_wb" type="car" begin="0" end="3600" from="E_J8" to="J1_W" probability="0.18056" departLane="best" departSpeed="desired"/>
    <flow id="x1_ns" type="car" begin="0" end="3600" from="N1_J1" to="J1_S1" probability="0.03350" departLane="best" departSpeed="desired"/>
    <flow id="x1_sn" type="car" begin="0" end="3600" from="S1_J1" to="J1_N1" probability="0.03350" departLane="best" departSpeed="desired"/>
    <flow id="x1_ne" type="car" begin="0" end="3600" from="N1_J1" to="J8_E" probability="0.00773" departLane="best" departSpeed="desired"/>
    <flow id="x1_nw" type="car" begin="0" end="3600" from="N1_J1" to="J1_W" probability="0.00773" departLane="best" departSpeed="desired"/>
    <flow id="x1_se" type="car" begin="0" end="3600" from="S1_J1" to="J8_E" probability="0.00773" departLane="best" departSpeed="desired"/>
    <flow id="x1_sw" type="car" begin="0" end="3600" from="S1_J1" to="J1_W" probability="0.00773" departLane="best" departSpeed="desired"/>
    <flow id="t1_en" type="car" begin="0" end="3600" from="W_J1" to="J1_N1" probability="0.00773" departLane="best" departSpeed="desired"/>
    <flow id="t1_wn" type="car" begin="0" end="3600" from="E_J8" to="J1_N1" probability="0.00773" departLane="best" departSpeed="desired"/>
    <flow id="t1_es" type="car" begin="0" end="3600" from="W_J1" to="J1_S1" probability="0.00773" departLane="best" departSpeed="desired"/>
    <flow id="t1_ws" type="car" begin="0" end="3600" from="E_J8" to="J1_S1" probability="0.00773" departLane="best" departSpeed="desired"/>
    <flow id="x2_ns" type="car" begin="0" end="3600" from="N2_J2" to="J2_S2" probability="0.03354" departLane="best" departSpeed="desired"/>
    <flow id="x2_sn" type="car" begin="0" end="3600" from="S2_J2" to="J2_N2" probability="0.03354" departLane="best" departSpeed="desired"/>
    <flow id="x2_ne" type="car" begin="0" end="3600" from="N2_J2" to="J8_E" probability="0.00774" departLane="best" departSpeed="desired"/>
    <flow id="x2_nw" type="car" begin="0" end="3600" from="N2_J2" to="J1_W" probability="0.00774" departLane="best" departSpeed="desired"/>
    <flow id="x2_se" type="car" begin="0" end="3600" from="S2_J2" to="J8_E" probability="0.00774" departLane="best" departSpeed="desired"/>
    <flow id="x2_sw" type="car" begin="0" end="3600" from="S2_J2" to="J1_W" probability="0.00774" departLane="best" departSpeed="desired"/>
    <flow id="t2_en" type="car" begin="0" end="3600" from="W_J1" to="J2_N2" probability="0.00774" departLane="best" departSpeed="desired"/>
    <flow id="t2_wn" type="car" begin="0" end="3600" from="E_J8" to="J2_N2" probability="0.00774" departLane="best" departSpeed="desired"/>
    <flow id="t2_es" type="car" begin="0" end="3600" from="W_J1" to="J2_S2" probability="0.00774" departLane="best" departSpeed="desired"/>
    <flow id="t2_ws" type="car" begin="0" end="3600" from="E_J8" to="J2_S2" probability="0.00774" departLane="best" departSpeed="desired"/>
    <flow id="x3_ns" type="car" begin="0" end="3600" from="N3_J3" to="J3_S3" probability="0.03742" departLane="best" departSpeed="desired"/>
    <flow id="x3_sn" type="car" begin="0" end="3600" from="S3_J3" to="J3_N3" probability="0.03742" departLane="best" departSpeed="desired"/>
    <flow id="x3_ne" type="car" begin="0" end="3600" from="N3_J3" to="J8_E" probability="0.00864" departLane="best" departSpeed="desired"/>
    <flow id="x3_nw" type="car" begin="0" end="3600" from="N3_J3" to="J1_W" probability="0.00864" departLane="best" departSpeed="desired"/>
    <flow id="x3_se" type="car" begin="0" end="3600" from="S3_J3" to="J8_E" probability="0.00864" departLane="best" departSpeed="desired"/>
    <flow id="x3_sw" type="car" begin="0" end="3600" from="S3_J3" to="J1_W" probability="0.00864" departLane="best" departSpeed="desired"/>
    <flow id="t3_en" type="car" begin="0" end="3600" from="W_J1" to="J3_N3" probability="0.00864" departLane="best" departSpeed="desired"/>
    <flow id="t3_wn" type="car" begin="0" end="3600" from="E_J8" to="J3_N3" probability="0.00864" departLane="best" departSpeed="desired"/>
    <flow id="t3_es" type="car" begin="0" end="3600" from="W_J1" to="J3_S3" probability="0.00864" departLane="best" departSpeed="desired"/>
    <flow id="t3_ws" type="car" begin="0" end="3600" from="E_J8" to="J3_S3" probability="0.00864" departLane="best" departSpeed="desired"/>
    <flow id="x4_ns" type="car" begin="0" end="3600" from="N4_J4" to="J4_S4" probability="0.03653" departLane="best" departSpeed="desired"/>
    <flow id="x4_sn" type="car" begin="0" end="3600" from="S4_J4" to="J4_N4" probability="0.03653" departLane="best" departSpeed="desired"/>
    <flow id="x4_ne" type="car" begin="0" end="3600" from="N4_J4" to="J8_E" probability="0.00843" departLane="best" departSpeed="desired"/>
    <flow id="x4_nw" type="car" begin="0" end="3600" from="N4_J4" to="J1_W" probability="0.00843" departLane="best" departSpeed="desired"/>
    <flow id="x4_se" type="car" begin="0" end="3600" from="S4_J4" to="J8_E" probability="0.00843" departLane="best" departSpeed="desired"/>
    <flow id="x4_sw" type="car" begin="0" end="3600" from="S4_J4" to="J1_W" probability="0.00843" departLane="best" departSpeed="desired"/>
    <flow id="t4_en" type="car" begin="0" end="3600" from="W_J1" to="J4_N4" probability="0.00843" departLane="best" departSpeed="desired"/>
    <flow id="t4_wn" type="car" begin="0" end="3600" from="E_J8" to="J4_N4" probability="0.00843" departLane="best" departSpeed="desired"/>
    <flow id="t4_es" type="car" begin="0" end="3600" from="W_J1" to="J4_S4" probability="0.00843" departLane="best" departSpeed="desired"/>
    <flow id="t4_ws" type="car" begin="0" end="3600" from="E_J8" to="J4_S4" probability="0.00843" departLane="best" departSpeed="desired"/>
    <flow id="x5_ns" type="car" begin="0" end="3600" from="N5_J5" to="J5_S5" probability="0.04158" departLane="best" departSpeed="desired"/>
    <flow id="x5_sn" type="car" begin="0" end="3600" from="S5_J5" to="J5_N5" probability="0.04158" departLane="best" departSpeed="desired"/>
    <flow id="x5_ne" type="car" begin="0" end="3600" from="N5_J5" to="J8_E" probability="0.00959" departLane="best" departSpeed="desired"/>
    <flow id="x5_nw" type="car" begin="0" end="3600" from="N5_J5" to="J1_W" probability="0.00959" departLane="best" departSpeed="desired"/>
    <flow id="x5_se" type="car" begin="0" end="3600" from="S5_J5" to="J8_E" probability="0.00959" departLane="best" departSpeed="desired"/>
    <flow id="x5_sw" type="car" begin="0" end="3600" from="S5_J5" to="J1_W" probability="0.00959" departLane="best" departSpeed="desired"/>
    <flow id="t5_en" type="car" begin="0" end="3600" from="W_J1" to="J5_N5" probability="0.00959" departLane="best" departSpeed="desired"/>
    <flow id="t5_wn" type="car" begin="0" end="3600" from="E_J8" to="J5_N5" probability="0.00959" departLane="best" departSpeed="desired"/>
    <flow id="t5_es" type="car" begin="0" end="3600" from="W_J1" to="J5_S5" probability="0.00959" departLane="best" departSpeed="desired"/>
    <flow id="t5_ws" type="car" begin="0" end="3600" from="E_J8" to="J5_S5" probability="0.00959" departLane="best" departSpeed="desired"/>
    <flow id="x6_ns" type="car" begin="0" end="3600" from="N6_J6" to="J6_S6" probability="0.04306" departLane="best" departSpeed="desired"/>
    <flow id="x6_sn" type="car" begin="0" end="3600" from="S6_J6" to="J6_N6" probability="0.04306" departLane="best" departSpeed="desired"/>
    <flow id="x6_ne" type="car" begin="0" end="3600" from="N6_J6" to="J8_E" probability="0.00994" departLane="best" departSpeed="desired"/>
    <flow id="x6_nw" type="car" begin="0" end="3600" from="N6_J6" to="J1_W" probability="0.00994" departLane="best" departSpeed="desired"/>
    <flow id="x6_se" type="car" begin="0" end="3600" from="S6_J6" to="J8_E" probability="0.00994" departLane="best" departSpeed="desired"/>
    <flow id="x6_sw" type="car" begin="0" end="3600" from="S6_J6" to="J1_W" probability="0.00994" departLane="best" departSpeed="desired"/>
    <flow id="t6_en" type="car" begin="0" end="3600" from="W_J1" to="J6_N6" probability="0.00994" departLane="best" departSpeed="desired"/>
    <flow id="t6_wn" type="car" begin="0" end="3600" from="E_J8" to="J6_N6" probability="0.00994" departLane="best" departSpeed="desired"/>
    <flow id="t6_es" type="car" begin="0" end="3600" from="W_J1" to="J6_S6" probability="0.00994" departLane="best" departSpeed="desired"/>
    <flow id="t6_ws" type="car" begin="0" end="3600" from="E_J8" to="J6_S6" probability="0.00994" departLane="best" departSpeed="desired"/>
    <flow id="x7_ns" type="car" begin="0" end="3600" from="N7_J7" to="J7_S7" probability="0.03853" departLane="best" departSpeed="desired"/>
    <flow id="x7_sn" type="car" begin="0" end="3600" from="S7_J7" to="J7_N7" probability="0.03853" departLane="best" departSpeed="desired"/>
    <flow id="x7_ne" type="car" begin="0" end="3600" from="N7_J7" to="J8_E" probability="0.00889" departLane="best" departSpeed="desired"/>
    <flow id="x7_nw" type="car" begin="0" end="3600" from="N7_J7" to="J1_W" probability="0.00889" departLane="best" departSpeed="desired"/>
    <flow id="x7_se" type="car" begin="0" end="3600" from="S7_J7" to="J8_E" probability="0.00889" departLane="best" departSpeed="desired"/>
    <flow id="x7_sw" type="car" begin="0" end="3600" from="S7_J7" to="J1_W" probability="0.00889" departLane="best" departSpeed="desired"/>
    <flow id="t7_en" type="car" begin="0" end="3600" from="W_J1" to="J7_N7" probability="0.00889" departLane="best" departSpeed="desired"/>
    <flow id="t7_wn" type="car" begin="0" end="3600" from="E_J8" to="J7_N7" probability="0.00889" departLane="best" departSpeed="desired"/>
    <flow id="t7_es" type="car" begin="0" end="3600" from="W_J1" to="J7_S7" probability="0.00889" departLane="best" departSpeed="desired"/>
    <flow id="t7_ws" type="car" begin="0" end="3600" from="E_J8" to="J7_S7" probability="0.00889" departLane="best" departSpeed="desired"/>
    <flow id="x8_ns" type="car" begin="0" end="3600" from="N8_J8" to="J8_S8" probability="0.03083" departLane="best" departSpeed="desired"/>
    <flow id="x8_sn" type="car" begin="0" end="3600" from="S8_J8" to="J8_N8" probability="0.03083" departLane="best" departSpeed="desired"/>
    <flow id="x8_ne" type="car" begin="0" end="3600" from="N8_J8" to="J8_E" probability="0.00712" departLane="best" departSpeed="desired"/>
    <flow id="x8_nw" type="car" begin="0" end="3600" from="N8_J8" to="J1_W" probability="0.00712" departLane="best" departSpeed="desired"/>
    <flow id="x8_se" type="car" begin="0" end="3600" from="S8_J8" to="J8_E" probability="0.00712" departLane="best" departSpeed="desired"/>
    <flow id="x8_sw" type="car" begin="0" end="3600" from="S8_J8" to="J1_W" probability="0.00712" departLane="best" departSpeed="desired"/>
    <flow id="t8_en" type="car" begin="0" end="3600" from="W_J1" to="J8_N8" probability="0.00712" departLane="best" departSpeed="desired"/>
    <flow id="t8_wn" type="car" begin="0" end="3600" from="E_J8" to="J8_N8" probability="0.00712" departLane="best" departSpeed="desired"/>
    <flow id="t8_es" type="car" begin="0" end="3600" from="W_J1" to="J8_S8" probability="0.00712" departLane="best" departSpeed="desired"/>
    <flow id="t8_ws" type="car" begin="0" end="3600" from="E_J8" to="J8_S8" probability="0.00712" departLane="best" departSpeed="desired"/>
    <trip id="lead00" type="lead" depart="596.9" from="W_J1" to="J8_E" departLane="best" departSpeed="desired"/>
    <trip id="lead01" type="lead" depart="655.7" from="E_J8" to="J1_W" departLane="best" departSpeed="desired"/>
    <trip id="lead02" type="lead" depart="730.6" from="N1_J1" to="J2_N2" departLane="best" departSpeed="desired"/>
    <trip id="lead03" type="lead" depart="780.1" from="E_J8" to="J3_N3" departLane="best" departSpeed="desired"/>
    <trip id="lead04" type="lead" depart="848.5" from="W_J1" to="J8_E" departLane="best" departSpeed="desired"/>
    <trip id="lead05" type="lead" depart="900.3" from="E_J8" to="J1_W" departLane="best" departSpeed="desired"/>
    <trip id="lead06" type="lead" depart="963.8" from="S1_J1" to="J7_N7" departLane="best" departSpeed="desired"/>
    <trip id="lead07" type="lead" depart="1029.1" from="E_J8" to="J1_N1" departLane="best" departSpeed="desired"/>
    <trip id="lead08" type="lead" depart="1093.1" from="W_J1" to="J8_E" departLane="best" departSpeed="desired"/>
    <trip id="lead09" type="lead" depart="1157.0" from="E_J8" to="J1_W" departLane="best" departSpeed="desired"/>
    <trip id="lead10" type="lead" depart="1224.7" from="N1_J1" to="J7_S7" departLane="best" departSpeed="desired"/>
    <trip id="lead11" type="lead" depart="1278.1" from="E_J8" to="J6_S6" departLane="best" departSpeed="desired"/>
    <trip id="lead12" type="lead" depart="1331.6" from="W_J1" to="J8_E" departLane="best" departSpeed="desired"/>
    <trip id="lead13" type="lead" depart="1408.6" from="E_J8" to="J1_W" departLane="best" departSpeed="desired"/>
    <trip id="lead14" type="lead" depart="1457.9" from="S1_J1" to="J7_N7" departLane="best" departSpeed="desired"/>
    <trip id="lead15" type="lead" depart="1521.6" from="E_J8" to="J6_N6" departLane="best" departSpeed="desired"/>
    <trip id="lead16" type="lead" depart="1590.4" from="W_J1" to="J8_E" departLane="best" departSpeed="desired"/>
    <trip id="lead17" type="lead" depart="1640.1" from="E_J8" to="J1_W" departLane="best" departSpeed="desired"/>
    <trip id="lead18" type="lead" depart="1706.9" from="N7_J7" to="J8_S8" departLane="best" departSpeed="desired"/>
    <trip id="lead19" type="lead" depart="1769.7" from="E_J8" to="J4_S4" departLane="best" departSpeed="desired"/>
    <trip id="lead20" type="lead" depart="1833.2" from="W_J1" to="J8_E" departLane="best" departSpeed="desired"/>
    <trip id="lead21" type="lead" depart="1899.8" from="E_J8" to="J1_W" departLane="best" departSpeed="desired"/>
    <trip id="lead22" type="lead" depart="1953.7" from="S5_J5" to="J8_S8" departLane="best" departSpeed="desired"/>
    <trip id="lead23" type="lead" depart="2007.5" from="E_J8" to="J1_N1" departLane="best" departSpeed="desired"/>
    <trip id="lead24" type="lead" depart="2077.7" from="W_J1" to="J8_E" departLane="best" departSpeed="desired"/>
    <trip id="lead25" type="lead" depart="2137.5" from="E_J8" to="J1_W" departLane="best" departSpeed="desired"/>
    <trip id="lead26" type="lead" depart="2203.4" from="S3_J3" to="J6_N6" departLane="best" departSpeed="desired"/>
    <trip id="lead27" type="lead" depart="2254.5" from="E_J8" to="J2_N2" departLane="best" departSpeed="desired"/>
    <trip id="lead28" type="lead" depart="2317.0" from="W_J1" to="J8_E" departLane="best" departSpeed="desired"/>
    <trip id="lead29" type="lead" depart="2376.6" from="E_J8" to="J1_W" departLane="best" departSpeed="desired"/>
    <trip id="lead30" type="lead" depart="2444.8" from="N2_J2" to="J6_S6" departLane="best" departSpeed="desired"/>
    <trip id="lead31" type="lead" depart="2511.6" from="E_J8" to="J2_N2" departLane="best" departSpeed="desired"/>
    <trip id="lead32" type="lead" depart="2578.1" from="W_J1" to="J8_E" departLane="best" departSpeed="desired"/>
    <trip id="lead33" type="lead" depart="2633.5" from="E_J8" to="J1_W" departLane="best" departSpeed="desired"/>
    <trip id="lead34" type="lead" depart="2692.4" from="S2_J2" to="J7_N7" departLane="best" departSpeed="desired"/>
    <trip id="lead35" type="lead" depart="2748.4" from="E_J8" to="J3_N3" departLane="best" departSpeed="desired"/>
    <trip id="lead36" type="lead" depart="2807.3" from="W_J1" to="J8_E" departLane="best" departSpeed="desired"/>
    <trip id="lead37" type="lead" depart="2883.9" from="E_J8" to="J1_W" departLane="best" departSpeed="desired"/>
    <trip id="lead38" type="lead" depart="2943.1" from="S6_J6" to="J7_N7" departLane="best" departSpeed="desired"/>
    <trip id="lead39" type="lead" depart="3009.4" from="E_J8" to="J6_N6" departLane="best" departSpeed="desired"/>
</routes>
