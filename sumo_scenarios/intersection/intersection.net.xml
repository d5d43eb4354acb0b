<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 04:35:07 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="intersection.nod.xml"/>
        <edge-files value="intersection.edg.xml"/>
        <connection-files value="intersection.con.xml"/>
    </input>

    <output>
        <output-file value="intersection.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-77.00,-77.00,77.00,77.00" origBoundary="-77.00,-77.00,77.00,77.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" allow="passenger" speed="9.19" length="18.95" width="3.50" shape="-5.25,17.00 -5.98,11.86 -8.19,8.19 -11.86,5.98 -17.00,5.25"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" allow="passenger" speed="22.22" length="34.00" width="3.50" shape="-5.25,17.00 -5.25,-17.00"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" allow="passenger" speed="12.04" length="11.03" width="3.50" shape="-5.25,17.00 -3.02,9.77 -0.91,7.03"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" allow="passenger" speed="4.93" length="6.56" width="3.50" shape="-5.25,17.00 -3.50,14.37 -1.75,13.50 -0.45,14.15"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" allow="passenger" speed="10.40" length="6.07" width="3.50" shape="-1.75,17.00 -2.61,10.99"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" allow="passenger" speed="22.22" length="34.00" width="3.50" shape="-1.75,17.00 -1.75,-17.00"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" allow="passenger" speed="11.19" length="3.57" width="3.50" shape="-1.75,17.00 -0.87,13.54"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="-1.75,17.00 -0.88,15.69"/>
    </edge>
    <edge id=":C_32" function="internal">
        <lane id=":C_32_0" index="0" allow="passenger" speed="12.04" length="22.35" width="3.50" shape="-0.91,7.03 2.54,2.54 9.77,-3.02 17.00,-5.25"/>
    </edge>
    <edge id=":C_33" function="internal">
        <lane id=":C_33_0" index="0" allow="passenger" speed="4.93" length="3.66" width="3.50" shape="-0.45,14.15 0.00,14.37 1.75,17.00"/>
    </edge>
    <edge id=":C_34" function="internal">
        <lane id=":C_34_0" index="0" allow="passenger" speed="10.40" length="18.52" width="3.50" shape="-2.61,10.99 -2.70,10.33 -5.56,5.56 -10.33,2.70 -17.00,1.75"/>
    </edge>
    <edge id=":C_35" function="internal">
        <lane id=":C_35_0" index="0" allow="passenger" speed="11.19" length="25.06" width="3.50" shape="-0.87,13.54 -0.06,10.34 4.31,4.31 10.34,-0.06 17.00,-1.75"/>
    </edge>
    <edge id=":C_36" function="internal">
        <lane id=":C_36_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="-0.88,15.69 0.00,15.25 0.88,15.69 1.75,17.00"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" allow="passenger" speed="9.19" length="18.95" width="3.50" shape="17.00,5.25 11.86,5.98 8.19,8.19 5.98,11.86 5.25,17.00"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" allow="passenger" speed="22.22" length="34.00" width="3.50" shape="17.00,5.25 -17.00,5.25"/>
    </edge>
    <edge id=":C_10" function="internal">
        <lane id=":C_10_0" index="0" allow="passenger" speed="12.04" length="33.37" width="3.50" shape="17.00,5.25 9.77,3.02 2.54,-2.54 -3.02,-9.77 -5.25,-17.00"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" allow="passenger" speed="4.93" length="10.22" width="3.50" shape="17.00,5.25 14.37,3.50 13.50,1.75 14.37,0.00 17.00,-1.75"/>
    </edge>
    <edge id=":C_12" function="internal">
        <lane id=":C_12_0" index="0" allow="passenger" speed="10.40" length="24.59" width="3.50" shape="17.00,1.75 10.33,2.70 5.56,5.56 2.70,10.33 1.75,17.00"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" allow="passenger" speed="22.22" length="34.00" width="3.50" shape="17.00,1.75 -17.00,1.75"/>
    </edge>
    <edge id=":C_14" function="internal">
        <lane id=":C_14_0" index="0" allow="passenger" speed="11.19" length="28.64" width="3.50" shape="17.00,1.75 10.34,0.06 4.31,-4.31 -0.06,-10.34 -1.75,-17.00"/>
    </edge>
    <edge id=":C_15" function="internal">
        <lane id=":C_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="17.00,1.75 15.69,0.88 15.25,0.00 15.69,-0.88 17.00,-1.75"/>
    </edge>
    <edge id=":C_16" function="internal">
        <lane id=":C_16_0" index="0" allow="passenger" speed="9.19" length="18.95" width="3.50" shape="5.25,-17.00 5.98,-11.86 8.19,-8.19 11.86,-5.98 17.00,-5.25"/>
    </edge>
    <edge id=":C_17" function="internal">
        <lane id=":C_17_0" index="0" allow="passenger" speed="22.22" length="34.00" width="3.50" shape="5.25,-17.00 5.25,17.00"/>
    </edge>
    <edge id=":C_18" function="internal">
        <lane id=":C_18_0" index="0" allow="passenger" speed="12.04" length="11.03" width="3.50" shape="5.25,-17.00 3.02,-9.77 0.91,-7.03"/>
    </edge>
    <edge id=":C_19" function="internal">
        <lane id=":C_19_0" index="0" allow="passenger" speed="4.93" length="6.56" width="3.50" shape="5.25,-17.00 3.50,-14.37 1.75,-13.50 0.45,-14.15"/>
    </edge>
    <edge id=":C_20" function="internal">
        <lane id=":C_20_0" index="0" allow="passenger" speed="10.40" length="6.07" width="3.50" shape="1.75,-17.00 2.61,-10.99"/>
    </edge>
    <edge id=":C_21" function="internal">
        <lane id=":C_21_0" index="0" allow="passenger" speed="22.22" length="34.00" width="3.50" shape="1.75,-17.00 1.75,17.00"/>
    </edge>
    <edge id=":C_22" function="internal">
        <lane id=":C_22_0" index="0" allow="passenger" speed="11.19" length="3.57" width="3.50" shape="1.75,-17.00 0.87,-13.54"/>
    </edge>
    <edge id=":C_23" function="internal">
        <lane id=":C_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="1.75,-17.00 0.88,-15.69"/>
    </edge>
    <edge id=":C_37" function="internal">
        <lane id=":C_37_0" index="0" allow="passenger" speed="12.04" length="22.35" width="3.50" shape="0.91,-7.03 -2.54,-2.54 -9.77,3.02 -17.00,5.25"/>
    </edge>
    <edge id=":C_38" function="internal">
        <lane id=":C_38_0" index="0" allow="passenger" speed="4.93" length="3.66" width="3.50" shape="0.45,-14.15 0.00,-14.37 -1.75,-17.00"/>
    </edge>
    <edge id=":C_39" function="internal">
        <lane id=":C_39_0" index="0" allow="passenger" speed="10.40" length="18.52" width="3.50" shape="2.61,-10.99 2.70,-10.33 5.56,-5.56 10.33,-2.70 17.00,-1.75"/>
    </edge>
    <edge id=":C_40" function="internal">
        <lane id=":C_40_0" index="0" allow="passenger" speed="11.19" length="25.06" width="3.50" shape="0.87,-13.54 0.06,-10.34 -4.31,-4.31 -10.34,0.06 -17.00,1.75"/>
    </edge>
    <edge id=":C_41" function="internal">
        <lane id=":C_41_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="0.88,-15.69 0.00,-15.25 -0.88,-15.69 -1.75,-17.00"/>
    </edge>
    <edge id=":C_24" function="internal">
        <lane id=":C_24_0" index="0" allow="passenger" speed="9.19" length="18.95" width="3.50" shape="-17.00,-5.25 -11.86,-5.98 -8.19,-8.19 -5.98,-11.86 -5.25,-17.00"/>
    </edge>
    <edge id=":C_25" function="internal">
        <lane id=":C_25_0" index="0" allow="passenger" speed="22.22" length="34.00" width="3.50" shape="-17.00,-5.25 17.00,-5.25"/>
    </edge>
    <edge id=":C_26" function="internal">
        <lane id=":C_26_0" index="0" allow="passenger" speed="12.04" length="33.37" width="3.50" shape="-17.00,-5.25 -9.77,-3.02 -2.54,2.54 3.02,9.77 5.25,17.00"/>
    </edge>
    <edge id=":C_27" function="internal">
        <lane id=":C_27_0" index="0" allow="passenger" speed="4.93" length="10.22" width="3.50" shape="-17.00,-5.25 -14.37,-3.50 -13.50,-1.75 -14.37,0.00 -17.00,1.75"/>
    </edge>
    <edge id=":C_28" function="internal">
        <lane id=":C_28_0" index="0" allow="passenger" speed="10.40" length="24.59" width="3.50" shape="-17.00,-1.75 -10.33,-2.70 -5.56,-5.56 -2.70,-10.33 -1.75,-17.00"/>
    </edge>
    <edge id=":C_29" function="internal">
        <lane id=":C_29_0" index="0" allow="passenger" speed="22.22" length="34.00" width="3.50" shape="-17.00,-1.75 17.00,-1.75"/>
    </edge>
    <edge id=":C_30" function="internal">
        <lane id=":C_30_0" index="0" allow="passenger" speed="11.19" length="28.64" width="3.50" shape="-17.00,-1.75 -10.34,-0.06 -4.31,4.31 0.06,10.34 1.75,17.00"/>
    </edge>
    <edge id=":C_31" function="internal">
        <lane id=":C_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="-17.00,-1.75 -15.69,-0.88 -15.25,0.00 -15.69,0.88 -17.00,1.75"/>
    </edge>

    <edge id="in_e" from="E" to="C" priority="1">
        <lane id="in_e_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="77.00,5.25 17.00,5.25"/>
        <lane id="in_e_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="77.00,1.75 17.00,1.75"/>
    </edge>
    <edge id="in_n" from="N" to="C" priority="1">
        <lane id="in_n_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-5.25,77.00 -5.25,17.00"/>
        <lane id="in_n_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-1.75,77.00 -1.75,17.00"/>
    </edge>
    <edge id="in_s" from="S" to="C" priority="1">
        <lane id="in_s_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="5.25,-77.00 5.25,-17.00"/>
        <lane id="in_s_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="1.75,-77.00 1.75,-17.00"/>
    </edge>
    <edge id="in_w" from="W" to="C" priority="1">
        <lane id="in_w_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-77.00,-5.25 -17.00,-5.25"/>
        <lane id="in_w_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-77.00,-1.75 -17.00,-1.75"/>
    </edge>
    <edge id="out_e" from="C" to="E" priority="1">
        <lane id="out_e_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="17.00,-5.25 77.00,-5.25"/>
        <lane id="out_e_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="17.00,-1.75 77.00,-1.75"/>
    </edge>
    <edge id="out_n" from="C" to="N" priority="1">
        <lane id="out_n_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="5.25,17.00 5.25,77.00"/>
        <lane id="out_n_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="1.75,17.00 1.75,77.00"/>
    </edge>
    <edge id="out_s" from="C" to="S" priority="1">
        <lane id="out_s_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-5.25,-17.00 -5.25,-77.00"/>
        <lane id="out_s_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-1.75,-17.00 -1.75,-77.00"/>
    </edge>
    <edge id="out_w" from="C" to="W" priority="1">
        <lane id="out_w_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-17.00,5.25 -77.00,5.25"/>
        <lane id="out_w_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-17.00,1.75 -77.00,1.75"/>
    </edge>

    <junction id="C" type="priority" x="0.00" y="0.00" incLanes="in_n_0 in_n_1 in_e_0 in_e_1 in_s_0 in_s_1 in_w_0 in_w_1" intLanes=":C_0_0 :C_1_0 :C_32_0 :C_33_0 :C_34_0 :C_5_0 :C_35_0 :C_36_0 :C_8_0 :C_9_0 :C_10_0 :C_11_0 :C_12_0 :C_13_0 :C_14_0 :C_15_0 :C_16_0 :C_17_0 :C_37_0 :C_38_0 :C_39_0 :C_21_0 :C_40_0 :C_41_0 :C_24_0 :C_25_0 :C_26_0 :C_27_0 :C_28_0 :C_29_0 :C_30_0 :C_31_0" shape="-7.00,17.00 7.00,17.00 7.28,13.94 8.11,11.44 9.50,9.50 11.44,8.11 13.94,7.28 17.00,7.00 17.00,-7.00 13.94,-7.28 11.44,-8.11 9.50,-9.50 8.11,-11.44 7.28,-13.94 7.00,-17.00 -7.00,-17.00 -7.28,-13.94 -8.11,-11.44 -9.50,-9.50 -11.44,-8.11 -13.94,-7.28 -17.00,-7.00 -17.00,7.00 -13.94,7.28 -11.44,8.11 -9.50,9.50 -8.11,11.44 -7.28,13.94" radius="10.00">
        <request index="0"  response="00000000000000000000000000000000" foes="10001000010001000010001000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="01110111110011000110011000010000" cont="0"/>
        <request index="2"  response="00000000001100110000000000100000" foes="01100110001100111110111000110000" cont="1"/>
        <request index="3"  response="01000100001000100001000110000000" foes="01000100001000100001000110000000" cont="1"/>
        <request index="4"  response="00000000000000000000000000000110" foes="10001000010001000010001000000110" cont="1"/>
        <request index="5"  response="00000000000000000000000000000000" foes="01110111110011000110011000000100" cont="0"/>
        <request index="6"  response="00000000001100110000000000000000" foes="01100110001100111110111000000000" cont="1"/>
        <request index="7"  response="01000100001000100001000100000000" foes="01000100001000100001000100001000" cont="1"/>
        <request index="8"  response="00000000001000100000000000000000" foes="01000100001000100000000010001000" cont="0"/>
        <request index="9"  response="00000000011001100000000001110111" foes="11001100011001100001000001110111" cont="0"/>
        <request index="10" response="00110011011001100010000001100110" foes="00110011111011100011000001100110" cont="0"/>
        <request index="11" response="00100010000100011000000001000100" foes="00100010000100011000000001000100" cont="0"/>
        <request index="12" response="00000000001000100000011000000000" foes="01000100001000100000011010001000" cont="0"/>
        <request index="13" response="00000000011001100000000001110111" foes="11001100011001100000010001110111" cont="0"/>
        <request index="14" response="00110011011001100000000001100110" foes="00110011111011100000000001100110" cont="0"/>
        <request index="15" response="00100010000100010000000001000100" foes="00100010000100010000100001000100" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00100010000000001000100001000100" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="01100110000100000111011111001100" cont="0"/>
        <request index="18" response="00000000001000000000000000110011" foes="11101110001100000110011000110011" cont="1"/>
        <request index="19" response="00010001100000000100010000100010" foes="00010001100000000100010000100010" cont="1"/>
        <request index="20" response="00000000000001100000000000000000" foes="00100010000001101000100001000100" cont="1"/>
        <request index="21" response="00000000000000000000000000000000" foes="01100110000001000111011111001100" cont="0"/>
        <request index="22" response="00000000000000000000000000110011" foes="11101110000000000110011000110011" cont="1"/>
        <request index="23" response="00010001000000000100010000100010" foes="00010001000010000100010000100010" cont="1"/>
        <request index="24" response="00000000000000000000000000100010" foes="00000000100010000100010000100010" cont="0"/>
        <request index="25" response="00000000011101110000000001100110" foes="00010000011101111100110001100110" cont="0"/>
        <request index="26" response="00100000011001100011001101100110" foes="00110000011001100011001111101110" cont="0"/>
        <request index="27" response="10000000010001000010001000010001" foes="10000000010001000010001000010001" cont="0"/>
        <request index="28" response="00000110000000000000000000100010" foes="00000110100010000100010000100010" cont="0"/>
        <request index="29" response="00000000011101110000000001100110" foes="00000100011101111100110001100110" cont="0"/>
        <request index="30" response="00000000011001100011001101100110" foes="00000000011001100011001111101110" cont="0"/>
        <request index="31" response="00000000010001000010001000010001" foes="00001000010001000010001000010001" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="77.00" y="0.00" incLanes="out_e_0 out_e_1" intLanes="" shape="77.00,0.00 77.00,-7.00 77.00,0.00" fringe="outer"/>
    <junction id="N" type="dead_end" x="0.00" y="77.00" incLanes="out_n_0 out_n_1" intLanes="" shape="0.00,77.00 7.00,77.00 0.00,77.00" fringe="outer"/>
    <junction id="S" type="dead_end" x="0.00" y="-77.00" incLanes="out_s_0 out_s_1" intLanes="" shape="0.00,-77.00 -7.00,-77.00 0.00,-77.00" fringe="outer"/>
    <junction id="W" type="dead_end" x="-77.00" y="0.00" incLanes="out_w_0 out_w_1" intLanes="" shape="-77.00,0.00 -77.00,7.00 -77.00,0.00" fringe="outer"/>

    <junction id=":C_32_0" type="internal" x="-0.91" y="7.03" incLanes=":C_2_0 in_s_0 in_s_1" intLanes=":C_5_0 :C_9_0 :C_10_0 :C_11_0 :C_13_0 :C_14_0 :C_15_0 :C_16_0 :C_17_0 :C_20_0 :C_21_0 :C_25_0 :C_26_0 :C_29_0 :C_30_0"/>
    <junction id=":C_33_0" type="internal" x="-0.45" y="14.15" incLanes=":C_3_0 in_e_0 in_e_1 in_s_0 in_s_1 in_w_0 in_w_1" intLanes=":C_7_0 :C_8_0 :C_12_0 :C_17_0 :C_21_0 :C_26_0 :C_30_0"/>
    <junction id=":C_34_0" type="internal" x="-2.61" y="10.99" incLanes=":C_4_0 in_n_0" intLanes=":C_1_0 :C_2_0 :C_9_0 :C_13_0 :C_18_0 :C_22_0 :C_27_0 :C_31_0"/>
    <junction id=":C_35_0" type="internal" x="-0.87" y="13.54" incLanes=":C_6_0 in_s_0 in_s_1" intLanes=":C_9_0 :C_10_0 :C_11_0 :C_13_0 :C_14_0 :C_15_0 :C_16_0 :C_17_0 :C_20_0 :C_21_0 :C_25_0 :C_26_0 :C_29_0 :C_30_0"/>
    <junction id=":C_36_0" type="internal" x="-0.88" y="15.69" incLanes=":C_7_0 in_e_0 in_e_1 in_s_0 in_s_1 in_w_0 in_w_1" intLanes=":C_3_0 :C_8_0 :C_12_0 :C_17_0 :C_21_0 :C_26_0 :C_30_0"/>
    <junction id=":C_37_0" type="internal" x="0.91" y="-7.03" incLanes=":C_18_0 in_n_0 in_n_1" intLanes=":C_0_0 :C_1_0 :C_4_0 :C_5_0 :C_9_0 :C_10_0 :C_13_0 :C_14_0 :C_21_0 :C_25_0 :C_26_0 :C_27_0 :C_29_0 :C_30_0 :C_31_0"/>
    <junction id=":C_38_0" type="internal" x="0.45" y="-14.15" incLanes=":C_19_0 in_e_0 in_e_1 in_n_0 in_n_1 in_w_0 in_w_1" intLanes=":C_1_0 :C_5_0 :C_10_0 :C_14_0 :C_23_0 :C_24_0 :C_28_0"/>
    <junction id=":C_39_0" type="internal" x="2.61" y="-10.99" incLanes=":C_20_0 in_s_0" intLanes=":C_2_0 :C_6_0 :C_11_0 :C_15_0 :C_17_0 :C_18_0 :C_25_0 :C_29_0"/>
    <junction id=":C_40_0" type="internal" x="0.87" y="-13.54" incLanes=":C_22_0 in_n_0 in_n_1" intLanes=":C_0_0 :C_1_0 :C_4_0 :C_5_0 :C_9_0 :C_10_0 :C_13_0 :C_14_0 :C_25_0 :C_26_0 :C_27_0 :C_29_0 :C_30_0 :C_31_0"/>
    <junction id=":C_41_0" type="internal" x="0.88" y="-15.69" incLanes=":C_23_0 in_e_0 in_e_1 in_n_0 in_n_1 in_w_0 in_w_1" intLanes=":C_1_0 :C_5_0 :C_10_0 :C_14_0 :C_19_0 :C_24_0 :C_28_0"/>

    <connection from="in_e" to="out_n" fromLane="0" toLane="0" via=":C_8_0" dir="r" state="m"/>
    <connection from="in_e" to="out_w" fromLane="0" toLane="0" via=":C_9_0" dir="s" state="m"/>
    <connection from="in_e" to="out_s" fromLane="0" toLane="0" via=":C_10_0" dir="l" state="m"/>
    <connection from="in_e" to="out_e" fromLane="0" toLane="1" via=":C_11_0" dir="t" state="m"/>
    <connection from="in_e" to="out_n" fromLane="1" toLane="1" via=":C_12_0" dir="r" state="m"/>
    <connection from="in_e" to="out_w" fromLane="1" toLane="1" via=":C_13_0" dir="s" state="m"/>
    <connection from="in_e" to="out_s" fromLane="1" toLane="1" via=":C_14_0" dir="l" state="m"/>
    <connection from="in_e" to="out_e" fromLane="1" toLane="1" via=":C_15_0" dir="t" state="m"/>
    <connection from="in_n" to="out_w" fromLane="0" toLane="0" via=":C_0_0" dir="r" state="M"/>
    <connection from="in_n" to="out_s" fromLane="0" toLane="0" via=":C_1_0" dir="s" state="M"/>
    <connection from="in_n" to="out_e" fromLane="0" toLane="0" via=":C_2_0" dir="l" state="m"/>
    <connection from="in_n" to="out_n" fromLane="0" toLane="1" via=":C_3_0" dir="t" state="m"/>
    <connection from="in_n" to="out_w" fromLane="1" toLane="1" via=":C_4_0" dir="r" state="m"/>
    <connection from="in_n" to="out_s" fromLane="1" toLane="1" via=":C_5_0" dir="s" state="M"/>
    <connection from="in_n" to="out_e" fromLane="1" toLane="1" via=":C_6_0" dir="l" state="m"/>
    <connection from="in_n" to="out_n" fromLane="1" toLane="1" via=":C_7_0" dir="t" state="m"/>
    <connection from="in_s" to="out_e" fromLane="0" toLane="0" via=":C_16_0" dir="r" state="M"/>
    <connection from="in_s" to="out_n" fromLane="0" toLane="0" via=":C_17_0" dir="s" state="M"/>
    <connection from="in_s" to="out_w" fromLane="0" toLane="0" via=":C_18_0" dir="l" state="m"/>
    <connection from="in_s" to="out_s" fromLane="0" toLane="1" via=":C_19_0" dir="t" state="m"/>
    <connection from="in_s" to="out_e" fromLane="1" toLane="1" via=":C_20_0" dir="r" state="m"/>
    <connection from="in_s" to="out_n" fromLane="1" toLane="1" via=":C_21_0" dir="s" state="M"/>
    <connection from="in_s" to="out_w" fromLane="1" toLane="1" via=":C_22_0" dir="l" state="m"/>
    <connection from="in_s" to="out_s" fromLane="1" toLane="1" via=":C_23_0" dir="t" state="m"/>
    <connection from="in_w" to="out_s" fromLane="0" toLane="0" via=":C_24_0" dir="r" state="m"/>
    <connection from="in_w" to="out_e" fromLane="0" toLane="0" via=":C_25_0" dir="s" state="m"/>
    <connection from="in_w" to="out_n" fromLane="0" toLane="0" via=":C_26_0" dir="l" state="m"/>
    <connection from="in_w" to="out_w" fromLane="0" toLane="1" via=":C_27_0" dir="t" state="m"/>
    <connection from="in_w" to="out_s" fromLane="1" toLane="1" via=":C_28_0" dir="r" state="m"/>
    <connection from="in_w" to="out_e" fromLane="1" toLane="1" via=":C_29_0" dir="s" state="m"/>
    <connection from="in_w" to="out_n" fromLane="1" toLane="1" via=":C_30_0" dir="l" state="m"/>
    <connection from="in_w" to="out_w" fromLane="1" toLane="1" via=":C_31_0" dir="t" state="m"/>

    <connection from=":C_0" to="out_w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_1" to="out_s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_2" to="out_e" fromLane="0" toLane="0" via=":C_32_0" dir="l" state="m"/>
    <connection from=":C_32" to="out_e" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_3" to="out_n" fromLane="0" toLane="1" via=":C_33_0" dir="t" state="m"/>
    <connection from=":C_33" to="out_n" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C_4" to="out_w" fromLane="0" toLane="1" via=":C_34_0" dir="r" state="m"/>
    <connection from=":C_34" to="out_w" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C_5" to="out_s" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_6" to="out_e" fromLane="0" toLane="1" via=":C_35_0" dir="l" state="m"/>
    <connection from=":C_35" to="out_e" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_7" to="out_n" fromLane="0" toLane="1" via=":C_36_0" dir="t" state="m"/>
    <connection from=":C_36" to="out_n" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C_8" to="out_n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_9" to="out_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_10" to="out_s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_11" to="out_e" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C_12" to="out_n" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C_13" to="out_w" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_14" to="out_s" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_15" to="out_e" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C_16" to="out_e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_17" to="out_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_18" to="out_w" fromLane="0" toLane="0" via=":C_37_0" dir="l" state="m"/>
    <connection from=":C_37" to="out_w" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_19" to="out_s" fromLane="0" toLane="1" via=":C_38_0" dir="t" state="m"/>
    <connection from=":C_38" to="out_s" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C_20" to="out_e" fromLane="0" toLane="1" via=":C_39_0" dir="r" state="m"/>
    <connection from=":C_39" to="out_e" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C_21" to="out_n" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_22" to="out_w" fromLane="0" toLane="1" via=":C_40_0" dir="l" state="m"/>
    <connection from=":C_40" to="out_w" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_23" to="out_s" fromLane="0" toLane="1" via=":C_41_0" dir="t" state="m"/>
    <connection from=":C_41" to="out_s" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C_24" to="out_s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_25" to="out_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_26" to="out_n" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_27" to="out_w" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C_28" to="out_s" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C_29" to="out_e" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_30" to="out_n" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_31" to="out_w" fromLane="0" toLane="1" dir="t" state="M"/>

</net>
