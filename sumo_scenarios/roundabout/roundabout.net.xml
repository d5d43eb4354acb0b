<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 04:27:00 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="roundabout.nod.xml"/>
        <edge-files value="roundabout.edg.xml"/>
        <connection-files value="roundabout.con.xml"/>
    </input>

    <output>
        <output-file value="roundabout.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
        <roundabouts.guess value="true"/>
    </processing>

    <building_defaults>
        <default.lanewidth value="3.5"/>
        <default.speed value="22.22"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="false"/>
    </tls_building>

    <junctions>
        <no-turnarounds.fringe value="true"/>
        <junctions.corner-detail value="5"/>
    </junctions>

    <report>
        <no-warnings value="false"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-100.00,-100.00,100.00,100.00" origBoundary="-100.00,-100.00,100.00,100.00" projParameter="!"/>

    <edge id=":rE_0" function="internal">
        <lane id=":rE_0_0" index="0" allow="passenger" speed="7.40" length="8.91" width="3.50" shape="40.01,5.25 37.87,5.58 36.09,6.56 34.66,8.21 33.59,10.50"/>
        <lane id=":rE_0_1" index="1" allow="passenger" speed="9.15" length="14.11" width="3.50" shape="40.01,1.75 36.70,2.28 33.93,3.87 31.69,6.53 29.99,10.25"/>
    </edge>
    <edge id=":rE_2" function="internal">
        <lane id=":rE_2_0" index="0" allow="passenger" speed="7.40" length="8.91" width="3.50" shape="33.59,-10.50 34.66,-8.21 36.09,-6.56 37.87,-5.58 40.01,-5.25"/>
    </edge>
    <edge id=":rE_3" function="internal">
        <lane id=":rE_3_0" index="0" allow="passenger" speed="17.57" length="21.62" width="3.50" shape="33.59,-10.50 35.40,-4.56 36.00,-0.00 35.40,4.56 33.59,10.50"/>
    </edge>
    <edge id=":rE_4" function="internal">
        <lane id=":rE_4_0" index="0" allow="passenger" speed="9.15" length="4.85" width="3.50" shape="29.99,-10.25 31.69,-6.53 32.18,-5.95"/>
    </edge>
    <edge id=":rE_5" function="internal">
        <lane id=":rE_5_0" index="0" allow="passenger" speed="17.37" length="21.12" width="3.50" shape="29.99,-10.25 31.79,-4.38 32.39,-0.00 31.79,4.38 29.99,10.25"/>
    </edge>
    <edge id=":rE_6" function="internal">
        <lane id=":rE_6_0" index="0" allow="passenger" speed="9.15" length="9.26" width="3.50" shape="32.18,-5.95 33.93,-3.87 36.70,-2.28 40.01,-1.75"/>
    </edge>
    <edge id=":rN_0" function="internal">
        <lane id=":rN_0_0" index="0" allow="passenger" speed="7.40" length="8.91" width="3.50" shape="-5.25,40.01 -5.58,37.87 -6.56,36.09 -8.21,34.66 -10.50,33.59"/>
        <lane id=":rN_0_1" index="1" allow="passenger" speed="9.15" length="14.11" width="3.50" shape="-1.75,40.01 -2.28,36.70 -3.87,33.93 -6.53,31.69 -10.25,29.99"/>
    </edge>
    <edge id=":rN_2" function="internal">
        <lane id=":rN_2_0" index="0" allow="passenger" speed="7.40" length="8.91" width="3.50" shape="10.50,33.59 8.21,34.66 6.56,36.09 5.58,37.87 5.25,40.01"/>
    </edge>
    <edge id=":rN_3" function="internal">
        <lane id=":rN_3_0" index="0" allow="passenger" speed="17.57" length="21.62" width="3.50" shape="10.50,33.59 4.56,35.40 0.00,36.00 -4.56,35.40 -10.50,33.59"/>
    </edge>
    <edge id=":rN_4" function="internal">
        <lane id=":rN_4_0" index="0" allow="passenger" speed="9.15" length="4.85" width="3.50" shape="10.25,29.99 6.53,31.69 5.95,32.18"/>
    </edge>
    <edge id=":rN_5" function="internal">
        <lane id=":rN_5_0" index="0" allow="passenger" speed="17.37" length="21.12" width="3.50" shape="10.25,29.99 4.38,31.79 0.00,32.39 -4.38,31.79 -10.25,29.99"/>
    </edge>
    <edge id=":rN_6" function="internal">
        <lane id=":rN_6_0" index="0" allow="passenger" speed="9.15" length="9.26" width="3.50" shape="5.95,32.18 3.87,33.93 2.28,36.70 1.75,40.01"/>
    </edge>
    <edge id=":rS_0" function="internal">
        <lane id=":rS_0_0" index="0" allow="passenger" speed="7.40" length="8.91" width="3.50" shape="5.25,-40.01 5.58,-37.87 6.56,-36.09 8.21,-34.66 10.50,-33.59"/>
        <lane id=":rS_0_1" index="1" allow="passenger" speed="9.15" length="14.11" width="3.50" shape="1.75,-40.01 2.28,-36.70 3.87,-33.93 6.53,-31.69 10.25,-29.99"/>
    </edge>
    <edge id=":rS_2" function="internal">
        <lane id=":rS_2_0" index="0" allow="passenger" speed="7.40" length="8.91" width="3.50" shape="-10.50,-33.59 -8.21,-34.66 -6.56,-36.09 -5.58,-37.87 -5.25,-40.01"/>
    </edge>
    <edge id=":rS_3" function="internal">
        <lane id=":rS_3_0" index="0" allow="passenger" speed="17.57" length="21.62" width="3.50" shape="-10.50,-33.59 -4.56,-35.40 -0.00,-36.00 4.56,-35.40 10.50,-33.59"/>
    </edge>
    <edge id=":rS_4" function="internal">
        <lane id=":rS_4_0" index="0" allow="passenger" speed="9.15" length="4.85" width="3.50" shape="-10.25,-29.99 -6.53,-31.69 -5.95,-32.18"/>
    </edge>
    <edge id=":rS_5" function="internal">
        <lane id=":rS_5_0" index="0" allow="passenger" speed="17.37" length="21.12" width="3.50" shape="-10.25,-29.99 -4.38,-31.79 -0.00,-32.39 4.38,-31.79 10.25,-29.99"/>
    </edge>
    <edge id=":rS_6" function="internal">
        <lane id=":rS_6_0" index="0" allow="passenger" speed="9.15" length="9.26" width="3.50" shape="-5.95,-32.18 -3.87,-33.93 -2.28,-36.70 -1.75,-40.01"/>
    </edge>
    <edge id=":rW_0" function="internal">
        <lane id=":rW_0_0" index="0" allow="passenger" speed="7.40" length="8.91" width="3.50" shape="-33.59,10.50 -34.66,8.21 -36.09,6.56 -37.87,5.58 -40.01,5.25"/>
    </edge>
    <edge id=":rW_1" function="internal">
        <lane id=":rW_1_0" index="0" allow="passenger" speed="17.57" length="21.62" width="3.50" shape="-33.59,10.50 -35.40,4.56 -36.00,0.00 -35.40,-4.56 -33.59,-10.50"/>
    </edge>
    <edge id=":rW_2" function="internal">
        <lane id=":rW_2_0" index="0" allow="passenger" speed="9.15" length="4.85" width="3.50" shape="-29.99,10.25 -31.69,6.53 -32.18,5.95"/>
    </edge>
    <edge id=":rW_3" function="internal">
        <lane id=":rW_3_0" index="0" allow="passenger" speed="17.37" length="21.12" width="3.50" shape="-29.99,10.25 -31.79,4.38 -32.39,0.00 -31.79,-4.38 -29.99,-10.25"/>
    </edge>
    <edge id=":rW_6" function="internal">
        <lane id=":rW_6_0" index="0" allow="passenger" speed="9.15" length="9.26" width="3.50" shape="-32.18,5.95 -33.93,3.87 -36.70,2.28 -40.01,1.75"/>
    </edge>
    <edge id=":rW_4" function="internal">
        <lane id=":rW_4_0" index="0" allow="passenger" speed="7.40" length="8.91" width="3.50" shape="-40.01,-5.25 -37.87,-5.58 -36.09,-6.56 -34.66,-8.21 -33.59,-10.50"/>
        <lane id=":rW_4_1" index="1" allow="passenger" speed="9.15" length="14.11" width="3.50" shape="-40.01,-1.75 -36.70,-2.28 -33.93,-3.87 -31.69,-6.53 -29.99,-10.25"/>
    </edge>

    <edge id="in_e" from="E" to="rE" priority="1">
        <lane id="in_e_0" index="0" allow="passenger" speed="22.22" length="59.99" width="3.50" shape="100.00,5.25 40.01,5.25"/>
        <lane id="in_e_1" index="1" allow="passenger" speed="22.22" length="59.99" width="3.50" shape="100.00,1.75 40.01,1.75"/>
    </edge>
    <edge id="in_n" from="N" to="rN" priority="1">
        <lane id="in_n_0" index="0" allow="passenger" speed="22.22" length="59.99" width="3.50" shape="-5.25,100.00 -5.25,40.01"/>
        <lane id="in_n_1" index="1" allow="passenger" speed="22.22" length="59.99" width="3.50" shape="-1.75,100.00 -1.75,40.01"/>
    </edge>
    <edge id="in_s" from="S" to="rS" priority="1">
        <lane id="in_s_0" index="0" allow="passenger" speed="22.22" length="59.99" width="3.50" shape="5.25,-100.00 5.25,-40.01"/>
        <lane id="in_s_1" index="1" allow="passenger" speed="22.22" length="59.99" width="3.50" shape="1.75,-100.00 1.75,-40.01"/>
    </edge>
    <edge id="in_w" from="W" to="rW" priority="1">
        <lane id="in_w_0" index="0" allow="passenger" speed="22.22" length="59.99" width="3.50" shape="-100.00,-5.25 -40.01,-5.25"/>
        <lane id="in_w_1" index="1" allow="passenger" speed="22.22" length="59.99" width="3.50" shape="-100.00,-1.75 -40.01,-1.75"/>
    </edge>
    <edge id="out_e" from="rE" to="E" priority="1">
        <lane id="out_e_0" index="0" allow="passenger" speed="22.22" length="59.99" width="3.50" shape="40.01,-5.25 100.00,-5.25"/>
        <lane id="out_e_1" index="1" allow="passenger" speed="22.22" length="59.99" width="3.50" shape="40.01,-1.75 100.00,-1.75"/>
    </edge>
    <edge id="out_n" from="rN" to="N" priority="1">
        <lane id="out_n_0" index="0" allow="passenger" speed="22.22" length="59.99" width="3.50" shape="5.25,40.01 5.25,100.00"/>
        <lane id="out_n_1" index="1" allow="passenger" speed="22.22" length="59.99" width="3.50" shape="1.75,40.01 1.75,100.00"/>
    </edge>
    <edge id="out_s" from="rS" to="S" priority="1">
        <lane id="out_s_0" index="0" allow="passenger" speed="22.22" length="59.99" width="3.50" shape="-5.25,-40.01 -5.25,-100.00"/>
        <lane id="out_s_1" index="1" allow="passenger" speed="22.22" length="59.99" width="3.50" shape="-1.75,-40.01 -1.75,-100.00"/>
    </edge>
    <edge id="out_w" from="rW" to="W" priority="1">
        <lane id="out_w_0" index="0" allow="passenger" speed="22.22" length="59.99" width="3.50" shape="-40.01,5.25 -100.00,5.25"/>
        <lane id="out_w_1" index="1" allow="passenger" speed="22.22" length="59.99" width="3.50" shape="-40.01,1.75 -100.00,1.75"/>
    </edge>
    <edge id="ring_en" from="rE" to="rN" priority="2" shape="30.00,0.00 29.74,3.92 28.98,7.76 27.72,11.48 25.98,15.00 23.80,18.26 21.21,21.21 18.26,23.80 15.00,25.98 11.48,27.72 7.76,28.98 3.92,29.74 0.00,30.00">
        <lane id="ring_en_0" index="0" allow="passenger" speed="22.22" length="31.47" width="3.50" shape="33.59,10.50 32.58,13.49 30.53,17.63 27.97,21.46 24.93,24.93 21.46,27.97 17.63,30.53 13.49,32.58 10.50,33.59"/>
        <lane id="ring_en_1" index="1" allow="passenger" speed="22.22" length="31.47" width="3.50" shape="29.99,10.25 29.34,12.15 27.50,15.88 25.19,19.33 22.45,22.45 19.33,25.19 15.88,27.50 12.15,29.34 10.25,29.99"/>
    </edge>
    <edge id="ring_nw" from="rN" to="rW" priority="2" shape="0.00,30.00 -3.92,29.74 -7.76,28.98 -11.48,27.72 -15.00,25.98 -18.26,23.80 -21.21,21.21 -23.80,18.26 -25.98,15.00 -27.72,11.48 -28.98,7.76 -29.74,3.92 -30.00,0.00">
        <lane id="ring_nw_0" index="0" allow="passenger" speed="22.22" length="31.47" width="3.50" shape="-10.50,33.59 -13.49,32.58 -17.63,30.53 -21.46,27.97 -24.93,24.93 -27.97,21.46 -30.53,17.63 -32.58,13.49 -33.59,10.50"/>
        <lane id="ring_nw_1" index="1" allow="passenger" speed="22.22" length="31.47" width="3.50" shape="-10.25,29.99 -12.15,29.34 -15.88,27.50 -19.33,25.19 -22.45,22.45 -25.19,19.33 -27.50,15.88 -29.34,12.15 -29.99,10.25"/>
    </edge>
    <edge id="ring_se" from="rS" to="rE" priority="2" shape="0.00,-30.00 3.92,-29.74 7.76,-28.98 11.48,-27.72 15.00,-25.98 18.26,-23.80 21.21,-21.21 23.80,-18.26 25.98,-15.00 27.72,-11.48 28.98,-7.76 29.74,-3.92 30.00,0.00">
        <lane id="ring_se_0" index="0" allow="passenger" speed="22.22" length="31.47" width="3.50" shape="10.50,-33.59 13.49,-32.58 17.63,-30.53 21.46,-27.97 24.93,-24.93 27.97,-21.46 30.53,-17.63 32.58,-13.49 33.59,-10.50"/>
        <lane id="ring_se_1" index="1" allow="passenger" speed="22.22" length="31.47" width="3.50" shape="10.25,-29.99 12.15,-29.34 15.88,-27.50 19.33,-25.19 22.45,-22.45 25.19,-19.33 27.50,-15.88 29.34,-12.15 29.99,-10.25"/>
    </edge>
    <edge id="ring_ws" from="rW" to="rS" priority="2" shape="-30.00,0.00 -29.74,-3.92 -28.98,-7.76 -27.72,-11.48 -25.98,-15.00 -23.80,-18.26 -21.21,-21.21 -18.26,-23.80 -15.00,-25.98 -11.48,-27.72 -7.76,-28.98 -3.92,-29.74 0.00,-30.00">
        <lane id="ring_ws_0" index="0" allow="passenger" speed="22.22" length="31.47" width="3.50" shape="-33.59,-10.50 -32.58,-13.49 -30.53,-17.63 -27.97,-21.46 -24.93,-24.93 -21.46,-27.97 -17.63,-30.53 -13.49,-32.58 -10.50,-33.59"/>
        <lane id="ring_ws_1" index="1" allow="passenger" speed="22.22" length="31.47" width="3.50" shape="-29.99,-10.25 -29.34,-12.15 -27.50,-15.88 -25.19,-19.33 -22.45,-22.45 -19.33,-25.19 -15.88,-27.50 -12.15,-29.34 -10.25,-29.99"/>
    </edge>

    <junction id="E" type="dead_end" x="100.00" y="0.00" incLanes="out_e_0 out_e_1" intLanes="" shape="100.00,0.00 100.00,-7.00 100.00,0.00" fringe="outer"/>
    <junction id="N" type="dead_end" x="0.00" y="100.00" incLanes="out_n_0 out_n_1" intLanes="" shape="0.00,100.00 7.00,100.00 0.00,100.00" fringe="outer"/>
    <junction id="S" type="dead_end" x="0.00" y="-100.00" incLanes="out_s_0 out_s_1" intLanes="" shape="0.00,-100.00 -7.00,-100.00 0.00,-100.00" fringe="outer"/>
    <junction id="W" type="dead_end" x="-100.00" y="0.00" incLanes="out_w_0 out_w_1" intLanes="" shape="-100.00,0.00 -100.00,7.00 -100.00,0.00" fringe="outer"/>
    <junction id="rE" type="priority" x="30.00" y="0.00" incLanes="in_e_0 in_e_1 ring_se_0 ring_se_1" intLanes=":rE_0_0 :rE_0_1 :rE_2_0 :rE_3_0 :rE_6_0 :rE_5_0" shape="40.01,7.00 40.01,-7.00 37.99,-7.40 37.17,-7.91 36.46,-8.62 35.87,-9.52 35.40,-10.63 28.18,-10.12 29.53,-5.96 30.35,-2.74 30.62,-0.00 30.35,2.74 29.53,5.96 28.18,10.12 35.40,10.63 36.46,8.62 37.17,7.91 37.99,7.40 38.94,7.10">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="010011" cont="0"/>
        <request index="4" response="001000" foes="001000" cont="1"/>
        <request index="5" response="000000" foes="000010" cont="0"/>
    </junction>
    <junction id="rN" type="priority" x="0.00" y="30.00" incLanes="in_n_0 in_n_1 ring_en_0 ring_en_1" intLanes=":rN_0_0 :rN_0_1 :rN_2_0 :rN_3_0 :rN_6_0 :rN_5_0" shape="-7.00,40.01 7.00,40.01 7.40,37.99 7.91,37.17 8.62,36.46 9.52,35.87 10.63,35.40 10.12,28.18 5.96,29.53 2.74,30.35 0.00,30.62 -2.74,30.35 -5.96,29.53 -10.12,28.18 -10.63,35.40 -8.62,36.46 -7.91,37.17 -7.40,37.99 -7.10,38.94">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="010011" cont="0"/>
        <request index="4" response="001000" foes="001000" cont="1"/>
        <request index="5" response="000000" foes="000010" cont="0"/>
    </junction>
    <junction id="rS" type="priority" x="0.00" y="-30.00" incLanes="in_s_0 in_s_1 ring_ws_0 ring_ws_1" intLanes=":rS_0_0 :rS_0_1 :rS_2_0 :rS_3_0 :rS_6_0 :rS_5_0" shape="10.12,-28.18 10.63,-35.40 8.62,-36.46 7.91,-37.17 7.40,-37.99 7.10,-38.94 7.00,-40.01 -7.00,-40.01 -7.40,-37.99 -7.91,-37.17 -8.62,-36.46 -9.52,-35.87 -10.63,-35.40 -10.12,-28.18 -5.96,-29.53 -2.74,-30.35 -0.00,-30.62 2.74,-30.35 5.96,-29.53">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="010011" cont="0"/>
        <request index="4" response="001000" foes="001000" cont="1"/>
        <request index="5" response="000000" foes="000010" cont="0"/>
    </junction>
    <junction id="rW" type="priority" x="-30.00" y="0.00" incLanes="ring_nw_0 ring_nw_1 in_w_0 in_w_1" intLanes=":rW_0_0 :rW_1_0 :rW_6_0 :rW_3_0 :rW_4_0 :rW_4_1" shape="-35.40,10.63 -28.18,10.12 -29.53,5.96 -30.35,2.74 -30.62,0.00 -30.35,-2.74 -29.53,-5.96 -28.18,-10.12 -35.40,-10.63 -36.46,-8.62 -37.17,-7.91 -37.99,-7.40 -38.94,-7.10 -40.01,-7.00 -40.01,7.00 -37.99,7.40 -37.17,7.91 -36.46,8.62 -35.87,9.52">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="110100" cont="0"/>
        <request index="2" response="000010" foes="000010" cont="1"/>
        <request index="3" response="000000" foes="100000" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001010" foes="001010" cont="0"/>
    </junction>

    <junction id=":rE_6_0" type="internal" x="32.18" y="-5.95" incLanes=":rE_4_0 ring_se_0" intLanes=":rE_3_0"/>
    <junction id=":rN_6_0" type="internal" x="5.95" y="32.18" incLanes=":rN_4_0 ring_en_0" intLanes=":rN_3_0"/>
    <junction id=":rS_6_0" type="internal" x="-5.95" y="-32.18" incLanes=":rS_4_0 ring_ws_0" intLanes=":rS_3_0"/>
    <junction id=":rW_6_0" type="internal" x="-32.18" y="5.95" incLanes=":rW_2_0 ring_nw_0" intLanes=":rW_1_0"/>

    <connection from="in_e" to="ring_en" fromLane="0" toLane="0" via=":rE_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="in_e" to="ring_en" fromLane="1" toLane="1" via=":rE_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="in_n" to="ring_nw" fromLane="0" toLane="0" via=":rN_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="in_n" to="ring_nw" fromLane="1" toLane="1" via=":rN_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="in_s" to="ring_se" fromLane="0" toLane="0" via=":rS_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="in_s" to="ring_se" fromLane="1" toLane="1" via=":rS_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="in_w" to="ring_ws" fromLane="0" toLane="0" via=":rW_4_0" dir="r" state="m" visibility="9.00"/>
    <connection from="in_w" to="ring_ws" fromLane="1" toLane="1" via=":rW_4_1" dir="r" state="m" visibility="9.00"/>
    <connection from="ring_en" to="out_n" fromLane="0" toLane="0" via=":rN_2_0" dir="r" state="M"/>
    <connection from="ring_en" to="ring_nw" fromLane="0" toLane="0" via=":rN_3_0" dir="s" state="M"/>
    <connection from="ring_en" to="out_n" fromLane="1" toLane="1" via=":rN_4_0" dir="r" state="m"/>
    <connection from="ring_en" to="ring_nw" fromLane="1" toLane="1" via=":rN_5_0" dir="s" state="M"/>
    <connection from="ring_nw" to="out_w" fromLane="0" toLane="0" via=":rW_0_0" dir="r" state="M"/>
    <connection from="ring_nw" to="ring_ws" fromLane="0" toLane="0" via=":rW_1_0" dir="s" state="M"/>
    <connection from="ring_nw" to="out_w" fromLane="1" toLane="1" via=":rW_2_0" dir="r" state="m"/>
    <connection from="ring_nw" to="ring_ws" fromLane="1" toLane="1" via=":rW_3_0" dir="s" state="M"/>
    <connection from="ring_se" to="out_e" fromLane="0" toLane="0" via=":rE_2_0" dir="r" state="M"/>
    <connection from="ring_se" to="ring_en" fromLane="0" toLane="0" via=":rE_3_0" dir="s" state="M"/>
    <connection from="ring_se" to="out_e" fromLane="1" toLane="1" via=":rE_4_0" dir="r" state="m"/>
    <connection from="ring_se" to="ring_en" fromLane="1" toLane="1" via=":rE_5_0" dir="s" state="M"/>
    <connection from="ring_ws" to="out_s" fromLane="0" toLane="0" via=":rS_2_0" dir="r" state="M"/>
    <connection from="ring_ws" to="ring_se" fromLane="0" toLane="0" via=":rS_3_0" dir="s" state="M"/>
    <connection from="ring_ws" to="out_s" fromLane="1" toLane="1" via=":rS_4_0" dir="r" state="m"/>
    <connection from="ring_ws" to="ring_se" fromLane="1" toLane="1" via=":rS_5_0" dir="s" state="M"/>

    <connection from=":rE_0" to="ring_en" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE_0" to="ring_en" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rE_2" to="out_e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE_3" to="ring_en" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_4" to="out_e" fromLane="0" toLane="1" via=":rE_6_0" dir="r" state="m"/>
    <connection from=":rE_6" to="out_e" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rE_5" to="ring_en" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rN_0" to="ring_nw" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN_0" to="ring_nw" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rN_2" to="out_n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN_3" to="ring_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_4" to="out_n" fromLane="0" toLane="1" via=":rN_6_0" dir="r" state="m"/>
    <connection from=":rN_6" to="out_n" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rN_5" to="ring_nw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rS_0" to="ring_se" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS_0" to="ring_se" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rS_2" to="out_s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS_3" to="ring_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_4" to="out_s" fromLane="0" toLane="1" via=":rS_6_0" dir="r" state="m"/>
    <connection from=":rS_6" to="out_s" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rS_5" to="ring_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rW_0" to="out_w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rW_1" to="ring_ws" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_2" to="out_w" fromLane="0" toLane="1" via=":rW_6_0" dir="r" state="m"/>
    <connection from=":rW_6" to="out_w" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rW_3" to="ring_ws" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rW_4" to="ring_ws" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rW_4" to="ring_ws" fromLane="1" toLane="1" dir="r" state="M"/>

    <roundabout nodes="rE rN rS rW" edges="ring_en ring_nw ring_se ring_ws"/>

</net>
