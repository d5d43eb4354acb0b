<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 04:27:00 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="bottleneck.nod.xml"/>
        <edge-files value="bottleneck.edg.xml"/>
        <connection-files value="bottleneck.con.xml"/>
    </input>

    <output>
        <output-file value="bottleneck.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,180.00,0.00" origBoundary="0.00,-14.00,180.00,14.00" projParameter="!"/>

    <edge id=":A_0" function="internal">
        <lane id=":A_0_0" index="0" allow="passenger" speed="22.22" length="21.21" width="3.50" shape="80.00,1.75 76.35,3.39 72.36,7.00 67.19,10.61 60.00,12.25"/>
        <lane id=":A_0_1" index="1" allow="passenger" speed="22.22" length="21.21" width="3.50" shape="80.00,1.75 76.26,2.84 72.10,5.25 66.89,7.66 60.00,8.75"/>
        <lane id=":A_0_2" index="2" allow="passenger" speed="22.22" length="21.21" width="3.50" shape="80.00,1.75 76.19,2.30 71.93,3.50 66.70,4.70 60.00,5.25"/>
        <lane id=":A_0_3" index="3" allow="passenger" speed="22.22" length="21.21" width="3.50" shape="80.00,1.75 60.00,1.75"/>
    </edge>
    <edge id=":A_4" function="internal">
        <lane id=":A_4_0" index="0" allow="passenger" speed="22.22" length="21.21" width="3.50" shape="60.00,-12.25 67.19,-10.61 72.36,-7.00 76.35,-3.39 80.00,-1.75"/>
        <lane id=":A_4_1" index="1" allow="passenger" speed="22.22" length="21.21" width="3.50" shape="60.00,-8.75 66.89,-7.66 72.10,-5.25 76.26,-2.84 80.00,-1.75"/>
        <lane id=":A_4_2" index="2" allow="passenger" speed="22.22" length="21.21" width="3.50" shape="60.00,-5.25 66.70,-4.70 71.93,-3.50 76.19,-2.30 80.00,-1.75"/>
        <lane id=":A_4_3" index="3" allow="passenger" speed="22.22" length="21.21" width="3.50" shape="60.00,-1.75 80.00,-1.75"/>
    </edge>
    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" allow="passenger" speed="22.22" length="21.21" width="3.50" shape="120.00,12.25 112.81,10.61 107.64,7.00 103.65,3.39 100.00,1.75"/>
        <lane id=":B_0_1" index="1" allow="passenger" speed="22.22" length="21.21" width="3.50" shape="120.00,8.75 113.11,7.66 107.90,5.25 103.74,2.84 100.00,1.75"/>
        <lane id=":B_0_2" index="2" allow="passenger" speed="22.22" length="21.21" width="3.50" shape="120.00,5.25 113.30,4.70 108.07,3.50 103.81,2.30 100.00,1.75"/>
        <lane id=":B_0_3" index="3" allow="passenger" speed="22.22" length="21.21" width="3.50" shape="120.00,1.75 100.00,1.75"/>
    </edge>
    <edge id=":B_4" function="internal">
        <lane id=":B_4_0" index="0" allow="passenger" speed="22.22" length="21.21" width="3.50" shape="100.00,-1.75 103.65,-3.39 107.64,-7.00 112.81,-10.61 120.00,-12.25"/>
        <lane id=":B_4_1" index="1" allow="passenger" speed="22.22" length="21.21" width="3.50" shape="100.00,-1.75 103.74,-2.84 107.90,-5.25 113.11,-7.66 120.00,-8.75"/>
        <lane id=":B_4_2" index="2" allow="passenger" speed="22.22" length="21.21" width="3.50" shape="100.00,-1.75 103.81,-2.30 108.07,-3.50 113.30,-4.70 120.00,-5.25"/>
        <lane id=":B_4_3" index="3" allow="passenger" speed="22.22" length="21.21" width="3.50" shape="100.00,-1.75 120.00,-1.75"/>
    </edge>

    <edge id="in_e" from="E" to="B" priority="-1">
        <lane id="in_e_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="180.00,12.25 120.00,12.25"/>
        <lane id="in_e_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="180.00,8.75 120.00,8.75"/>
        <lane id="in_e_2" index="2" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="180.00,5.25 120.00,5.25"/>
        <lane id="in_e_3" index="3" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="180.00,1.75 120.00,1.75"/>
    </edge>
    <edge id="in_w" from="W" to="A" priority="-1">
        <lane id="in_w_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="0.00,-12.25 60.00,-12.25"/>
        <lane id="in_w_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="0.00,-8.75 60.00,-8.75"/>
        <lane id="in_w_2" index="2" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="0.00,-5.25 60.00,-5.25"/>
        <lane id="in_w_3" index="3" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="0.00,-1.75 60.00,-1.75"/>
    </edge>
    <edge id="neck_e" from="A" to="B" priority="-1">
        <lane id="neck_e_0" index="0" allow="passenger" speed="22.22" length="20.00" width="3.50" shape="80.00,-1.75 100.00,-1.75"/>
    </edge>
    <edge id="neck_w" from="B" to="A" priority="-1">
        <lane id="neck_w_0" index="0" allow="passenger" speed="22.22" length="20.00" width="3.50" shape="100.00,1.75 80.00,1.75"/>
    </edge>
    <edge id="out_e" from="B" to="E" priority="-1">
        <lane id="out_e_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="120.00,-12.25 180.00,-12.25"/>
        <lane id="out_e_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="120.00,-8.75 180.00,-8.75"/>
        <lane id="out_e_2" index="2" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="120.00,-5.25 180.00,-5.25"/>
        <lane id="out_e_3" index="3" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="120.00,-1.75 180.00,-1.75"/>
    </edge>
    <edge id="out_w" from="A" to="W" priority="-1">
        <lane id="out_w_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="60.00,12.25 0.00,12.25"/>
        <lane id="out_w_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="60.00,8.75 0.00,8.75"/>
        <lane id="out_w_2" index="2" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="60.00,5.25 0.00,5.25"/>
        <lane id="out_w_3" index="3" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="60.00,1.75 0.00,1.75"/>
    </edge>

    <junction id="A" type="priority" x="70.00" y="0.00" incLanes="neck_w_0 in_w_0 in_w_1 in_w_2 in_w_3" intLanes=":A_0_0 :A_0_1 :A_0_2 :A_0_3 :A_4_0 :A_4_1 :A_4_2 :A_4_3" shape="60.00,-14.00 80.00,-3.50 80.00,3.50 60.00,14.00" customShape="1">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="00000000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="00000000" cont="0"/>
        <request index="4" response="11100000" foes="11100000" cont="0"/>
        <request index="5" response="11000000" foes="11010000" cont="0"/>
        <request index="6" response="10000000" foes="10110000" cont="0"/>
        <request index="7" response="00000000" foes="01110000" cont="0"/>
    </junction>
    <junction id="B" type="priority" x="110.00" y="0.00" incLanes="in_e_0 in_e_1 in_e_2 in_e_3 neck_e_0" intLanes=":B_0_0 :B_0_1 :B_0_2 :B_0_3 :B_4_0 :B_4_1 :B_4_2 :B_4_3" shape="120.00,-14.00 100.00,-3.50 100.00,3.50 120.00,14.00" customShape="1">
        <request index="0" response="00001110" foes="00001110" cont="0"/>
        <request index="1" response="00001100" foes="00001101" cont="0"/>
        <request index="2" response="00001000" foes="00001011" cont="0"/>
        <request index="3" response="00000000" foes="00000111" cont="0"/>
        <request index="4" response="00000000" foes="00000000" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00000000" cont="0"/>
        <request index="7" response="00000000" foes="00000000" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="180.00" y="0.00" incLanes="out_e_0 out_e_1 out_e_2 out_e_3" intLanes="" shape="180.00,0.00 180.00,-14.00 180.00,0.00" fringe="outer"/>
    <junction id="W" type="dead_end" x="0.00" y="0.00" incLanes="out_w_0 out_w_1 out_w_2 out_w_3" intLanes="" shape="0.00,0.00 0.00,14.00 0.00,0.00" fringe="outer"/>

    <connection from="in_e" to="neck_w" fromLane="0" toLane="0" via=":B_0_0" dir="s" state="m"/>
    <connection from="in_e" to="neck_w" fromLane="1" toLane="0" via=":B_0_1" dir="s" state="m"/>
    <connection from="in_e" to="neck_w" fromLane="2" toLane="0" via=":B_0_2" dir="s" state="m"/>
    <connection from="in_e" to="neck_w" fromLane="3" toLane="0" keepClear="0" via=":B_0_3" dir="s" state="M"/>
    <connection from="in_w" to="neck_e" fromLane="0" toLane="0" via=":A_4_0" dir="s" state="m"/>
    <connection from="in_w" to="neck_e" fromLane="1" toLane="0" via=":A_4_1" dir="s" state="m"/>
    <connection from="in_w" to="neck_e" fromLane="2" toLane="0" via=":A_4_2" dir="s" state="m"/>
    <connection from="in_w" to="neck_e" fromLane="3" toLane="0" via=":A_4_3" dir="s" state="M"/>
    <connection from="neck_e" to="out_e" fromLane="0" toLane="0" keepClear="0" via=":B_4_0" dir="s" state="M"/>
    <connection from="neck_e" to="out_e" fromLane="0" toLane="1" keepClear="0" via=":B_4_1" dir="s" state="M"/>
    <connection from="neck_e" to="out_e" fromLane="0" toLane="2" keepClear="0" via=":B_4_2" dir="s" state="M"/>
    <connection from="neck_e" to="out_e" fromLane="0" toLane="3" keepClear="0" via=":B_4_3" dir="s" state="M"/>
    <connection from="neck_w" to="out_w" fromLane="0" toLane="0" via=":A_0_0" dir="s" state="M"/>
    <connection from="neck_w" to="out_w" fromLane="0" toLane="1" via=":A_0_1" dir="s" state="M"/>
    <connection from="neck_w" to="out_w" fromLane="0" toLane="2" via=":A_0_2" dir="s" state="M"/>
    <connection from="neck_w" to="out_w" fromLane="0" toLane="3" via=":A_0_3" dir="s" state="M"/>

    <connection from=":A_0" to="out_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_0" to="out_w" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A_0" to="out_w" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A_0" to="out_w" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":A_4" to="neck_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_4" to="neck_e" fromLane="1" toLane="0" dir="s" state="M"/>
    <connection from=":A_4" to="neck_e" fromLane="2" toLane="0" dir="s" state="M"/>
    <connection from=":A_4" to="neck_e" fromLane="3" toLane="0" dir="s" state="M"/>
    <connection from=":B_0" to="neck_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_0" to="neck_w" fromLane="1" toLane="0" dir="s" state="M"/>
    <connection from=":B_0" to="neck_w" fromLane="2" toLane="0" dir="s" state="M"/>
    <connection from=":B_0" to="neck_w" fromLane="3" toLane="0" dir="s" state="M"/>
    <connection from=":B_4" to="out_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_4" to="out_e" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B_4" to="out_e" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B_4" to="out_e" fromLane="3" toLane="3" dir="s" state="M"/>

</net>
