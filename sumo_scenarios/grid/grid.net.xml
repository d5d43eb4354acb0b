<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 04:27:00 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="grid.nod.xml"/>
        <edge-files value="grid.edg.xml"/>
        <connection-files value="grid.con.xml"/>
    </input>

    <output>
        <output-file value="grid.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-71.00,-71.00,371.00,371.00" origBoundary="-71.00,-71.00,371.00,371.00" projParameter="!"/>

    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="-5.25,11.00 -5.61,8.48 -6.69,6.69 -8.48,5.61 -11.00,5.25"/>
        <lane id=":J00_0_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="-5.25,11.00 -5.61,6.95 -6.69,4.06 -8.48,2.33 -11.00,1.75"/>
    </edge>
    <edge id=":J00_2" function="internal">
        <lane id=":J00_2_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-5.25,11.00 -5.25,-11.00"/>
        <lane id=":J00_2_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-5.25,11.00 -4.70,4.75 -3.50,-0.00 -2.30,-4.75 -1.75,-11.00"/>
        <lane id=":J00_2_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-1.75,11.00 -1.75,-11.00"/>
    </edge>
    <edge id=":J00_5" function="internal">
        <lane id=":J00_5_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="-1.75,11.00 -0.65,5.56 0.00,4.36"/>
        <lane id=":J00_5_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="-1.75,11.00 -0.95,5.42"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="-1.75,11.00 -0.88,9.69"/>
    </edge>
    <edge id=":J00_32" function="internal">
        <lane id=":J00_32_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="0.00,4.36 2.23,0.29 6.32,-3.68 11.00,-5.25"/>
    </edge>
    <edge id=":J00_33" function="internal">
        <lane id=":J00_33_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="-0.95,5.42 1.44,1.44 5.42,-0.95 11.00,-1.75"/>
    </edge>
    <edge id=":J00_34" function="internal">
        <lane id=":J00_34_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="-0.88,9.69 0.00,9.25 0.88,9.69 1.75,11.00"/>
    </edge>
    <edge id=":J00_8" function="internal">
        <lane id=":J00_8_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="11.00,5.25 8.48,5.61 6.69,6.69 5.61,8.48 5.25,11.00"/>
        <lane id=":J00_8_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="11.00,5.25 6.95,5.61 4.06,6.69 2.33,8.48 1.75,11.00"/>
    </edge>
    <edge id=":J00_10" function="internal">
        <lane id=":J00_10_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="11.00,5.25 -11.00,5.25"/>
        <lane id=":J00_10_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="11.00,5.25 4.75,4.70 -0.00,3.50 -4.75,2.30 -11.00,1.75"/>
        <lane id=":J00_10_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="11.00,1.75 -11.00,1.75"/>
    </edge>
    <edge id=":J00_13" function="internal">
        <lane id=":J00_13_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="11.00,1.75 5.56,0.65 0.29,-2.23 -3.68,-6.32 -5.25,-11.00"/>
        <lane id=":J00_13_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="11.00,1.75 5.42,0.95 1.44,-1.44 -0.95,-5.42 -1.75,-11.00"/>
    </edge>
    <edge id=":J00_15" function="internal">
        <lane id=":J00_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="11.00,1.75 9.69,0.88 9.25,0.00 9.69,-0.88 11.00,-1.75"/>
    </edge>
    <edge id=":J00_16" function="internal">
        <lane id=":J00_16_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="5.25,-11.00 5.61,-8.48 6.69,-6.69 8.48,-5.61 11.00,-5.25"/>
        <lane id=":J00_16_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="5.25,-11.00 5.61,-6.95 6.69,-4.06 8.48,-2.33 11.00,-1.75"/>
    </edge>
    <edge id=":J00_18" function="internal">
        <lane id=":J00_18_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="5.25,-11.00 5.25,11.00"/>
        <lane id=":J00_18_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="5.25,-11.00 4.70,-4.75 3.50,-0.00 2.30,4.75 1.75,11.00"/>
        <lane id=":J00_18_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="1.75,-11.00 1.75,11.00"/>
    </edge>
    <edge id=":J00_21" function="internal">
        <lane id=":J00_21_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="1.75,-11.00 0.65,-5.56 -0.00,-4.36"/>
        <lane id=":J00_21_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="1.75,-11.00 0.95,-5.42"/>
    </edge>
    <edge id=":J00_23" function="internal">
        <lane id=":J00_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="1.75,-11.00 0.87,-9.69"/>
    </edge>
    <edge id=":J00_35" function="internal">
        <lane id=":J00_35_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="-0.00,-4.36 -2.23,-0.29 -6.32,3.68 -11.00,5.25"/>
    </edge>
    <edge id=":J00_36" function="internal">
        <lane id=":J00_36_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="0.95,-5.42 -1.44,-1.44 -5.42,0.95 -11.00,1.75"/>
    </edge>
    <edge id=":J00_37" function="internal">
        <lane id=":J00_37_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="0.87,-9.69 0.00,-9.25 -0.87,-9.69 -1.75,-11.00"/>
    </edge>
    <edge id=":J00_24" function="internal">
        <lane id=":J00_24_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="-11.00,-5.25 -8.48,-5.61 -6.69,-6.69 -5.61,-8.48 -5.25,-11.00"/>
        <lane id=":J00_24_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="-11.00,-5.25 -6.95,-5.61 -4.06,-6.69 -2.33,-8.48 -1.75,-11.00"/>
    </edge>
    <edge id=":J00_26" function="internal">
        <lane id=":J00_26_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-11.00,-5.25 11.00,-5.25"/>
        <lane id=":J00_26_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-11.00,-5.25 -4.75,-4.70 -0.00,-3.50 4.75,-2.30 11.00,-1.75"/>
        <lane id=":J00_26_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-11.00,-1.75 11.00,-1.75"/>
    </edge>
    <edge id=":J00_29" function="internal">
        <lane id=":J00_29_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="-11.00,-1.75 -5.56,-0.65 -0.29,2.23 3.68,6.32 5.25,11.00"/>
        <lane id=":J00_29_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="-11.00,-1.75 -5.42,-0.95 -1.44,1.44 0.95,5.42 1.75,11.00"/>
    </edge>
    <edge id=":J00_31" function="internal">
        <lane id=":J00_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="-11.00,-1.75 -9.69,-0.87 -9.25,0.00 -9.69,0.87 -11.00,1.75"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="-5.25,111.00 -5.61,108.48 -6.69,106.69 -8.48,105.61 -11.00,105.25"/>
        <lane id=":J01_0_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="-5.25,111.00 -5.61,106.95 -6.69,104.06 -8.48,102.33 -11.00,101.75"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-5.25,111.00 -5.25,89.00"/>
        <lane id=":J01_2_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-5.25,111.00 -4.70,104.75 -3.50,100.00 -2.30,95.25 -1.75,89.00"/>
        <lane id=":J01_2_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-1.75,111.00 -1.75,89.00"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="-1.75,111.00 -0.65,105.56 -0.00,104.36"/>
        <lane id=":J01_5_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="-1.75,111.00 -0.95,105.42"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="-1.75,111.00 -0.88,109.69"/>
    </edge>
    <edge id=":J01_32" function="internal">
        <lane id=":J01_32_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="-0.00,104.36 2.23,100.29 6.32,96.32 11.00,94.75"/>
    </edge>
    <edge id=":J01_33" function="internal">
        <lane id=":J01_33_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="-0.95,105.42 1.44,101.44 5.42,99.05 11.00,98.25"/>
    </edge>
    <edge id=":J01_34" function="internal">
        <lane id=":J01_34_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="-0.88,109.69 0.00,109.25 0.88,109.69 1.75,111.00"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="11.00,105.25 8.48,105.61 6.69,106.69 5.61,108.48 5.25,111.00"/>
        <lane id=":J01_8_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="11.00,105.25 6.95,105.61 4.06,106.69 2.33,108.48 1.75,111.00"/>
    </edge>
    <edge id=":J01_10" function="internal">
        <lane id=":J01_10_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="11.00,105.25 -11.00,105.25"/>
        <lane id=":J01_10_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="11.00,105.25 4.75,104.70 -0.00,103.50 -4.75,102.30 -11.00,101.75"/>
        <lane id=":J01_10_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="11.00,101.75 -11.00,101.75"/>
    </edge>
    <edge id=":J01_13" function="internal">
        <lane id=":J01_13_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="11.00,101.75 5.56,100.65 0.29,97.77 -3.68,93.68 -5.25,89.00"/>
        <lane id=":J01_13_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="11.00,101.75 5.42,100.95 1.44,98.56 -0.95,94.58 -1.75,89.00"/>
    </edge>
    <edge id=":J01_15" function="internal">
        <lane id=":J01_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="11.00,101.75 9.69,100.88 9.25,100.00 9.69,99.12 11.00,98.25"/>
    </edge>
    <edge id=":J01_16" function="internal">
        <lane id=":J01_16_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="5.25,89.00 5.61,91.52 6.69,93.31 8.48,94.39 11.00,94.75"/>
        <lane id=":J01_16_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="5.25,89.00 5.61,93.05 6.69,95.94 8.48,97.67 11.00,98.25"/>
    </edge>
    <edge id=":J01_18" function="internal">
        <lane id=":J01_18_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="5.25,89.00 5.25,111.00"/>
        <lane id=":J01_18_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="5.25,89.00 4.70,95.25 3.50,100.00 2.30,104.75 1.75,111.00"/>
        <lane id=":J01_18_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="1.75,89.00 1.75,111.00"/>
    </edge>
    <edge id=":J01_21" function="internal">
        <lane id=":J01_21_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="1.75,89.00 0.65,94.44 0.00,95.64"/>
        <lane id=":J01_21_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="1.75,89.00 0.95,94.58"/>
    </edge>
    <edge id=":J01_23" function="internal">
        <lane id=":J01_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="1.75,89.00 0.88,90.31"/>
    </edge>
    <edge id=":J01_35" function="internal">
        <lane id=":J01_35_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="0.00,95.64 -2.23,99.71 -6.32,103.68 -11.00,105.25"/>
    </edge>
    <edge id=":J01_36" function="internal">
        <lane id=":J01_36_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="0.95,94.58 -1.44,98.56 -5.42,100.95 -11.00,101.75"/>
    </edge>
    <edge id=":J01_37" function="internal">
        <lane id=":J01_37_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="0.88,90.31 0.00,90.75 -0.88,90.31 -1.75,89.00"/>
    </edge>
    <edge id=":J01_24" function="internal">
        <lane id=":J01_24_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="-11.00,94.75 -8.48,94.39 -6.69,93.31 -5.61,91.52 -5.25,89.00"/>
        <lane id=":J01_24_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="-11.00,94.75 -6.95,94.39 -4.06,93.31 -2.33,91.52 -1.75,89.00"/>
    </edge>
    <edge id=":J01_26" function="internal">
        <lane id=":J01_26_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-11.00,94.75 11.00,94.75"/>
        <lane id=":J01_26_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-11.00,94.75 -4.75,95.30 -0.00,96.50 4.75,97.70 11.00,98.25"/>
        <lane id=":J01_26_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-11.00,98.25 11.00,98.25"/>
    </edge>
    <edge id=":J01_29" function="internal">
        <lane id=":J01_29_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="-11.00,98.25 -5.56,99.35 -0.29,102.23 3.68,106.32 5.25,111.00"/>
        <lane id=":J01_29_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="-11.00,98.25 -5.42,99.05 -1.44,101.44 0.95,105.42 1.75,111.00"/>
    </edge>
    <edge id=":J01_31" function="internal">
        <lane id=":J01_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="-11.00,98.25 -9.69,99.12 -9.25,100.00 -9.69,100.88 -11.00,101.75"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="-5.25,211.00 -5.61,208.48 -6.69,206.69 -8.48,205.61 -11.00,205.25"/>
        <lane id=":J02_0_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="-5.25,211.00 -5.61,206.95 -6.69,204.06 -8.48,202.33 -11.00,201.75"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-5.25,211.00 -5.25,189.00"/>
        <lane id=":J02_2_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-5.25,211.00 -4.70,204.75 -3.50,200.00 -2.30,195.25 -1.75,189.00"/>
        <lane id=":J02_2_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-1.75,211.00 -1.75,189.00"/>
    </edge>
    <edge id=":J02_5" function="internal">
        <lane id=":J02_5_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="-1.75,211.00 -0.65,205.56 -0.00,204.36"/>
        <lane id=":J02_5_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="-1.75,211.00 -0.95,205.42"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="-1.75,211.00 -0.88,209.69"/>
    </edge>
    <edge id=":J02_32" function="internal">
        <lane id=":J02_32_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="-0.00,204.36 2.23,200.29 6.32,196.32 11.00,194.75"/>
    </edge>
    <edge id=":J02_33" function="internal">
        <lane id=":J02_33_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="-0.95,205.42 1.44,201.44 5.42,199.05 11.00,198.25"/>
    </edge>
    <edge id=":J02_34" function="internal">
        <lane id=":J02_34_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="-0.88,209.69 0.00,209.25 0.88,209.69 1.75,211.00"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="11.00,205.25 8.48,205.61 6.69,206.69 5.61,208.48 5.25,211.00"/>
        <lane id=":J02_8_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="11.00,205.25 6.95,205.61 4.06,206.69 2.33,208.48 1.75,211.00"/>
    </edge>
    <edge id=":J02_10" function="internal">
        <lane id=":J02_10_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="11.00,205.25 -11.00,205.25"/>
        <lane id=":J02_10_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="11.00,205.25 4.75,204.70 -0.00,203.50 -4.75,202.30 -11.00,201.75"/>
        <lane id=":J02_10_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="11.00,201.75 -11.00,201.75"/>
    </edge>
    <edge id=":J02_13" function="internal">
        <lane id=":J02_13_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="11.00,201.75 5.56,200.65 0.29,197.77 -3.68,193.68 -5.25,189.00"/>
        <lane id=":J02_13_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="11.00,201.75 5.42,200.95 1.44,198.56 -0.95,194.58 -1.75,189.00"/>
    </edge>
    <edge id=":J02_15" function="internal">
        <lane id=":J02_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="11.00,201.75 9.69,200.88 9.25,200.00 9.69,199.12 11.00,198.25"/>
    </edge>
    <edge id=":J02_16" function="internal">
        <lane id=":J02_16_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="5.25,189.00 5.61,191.52 6.69,193.31 8.48,194.39 11.00,194.75"/>
        <lane id=":J02_16_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="5.25,189.00 5.61,193.05 6.69,195.94 8.48,197.67 11.00,198.25"/>
    </edge>
    <edge id=":J02_18" function="internal">
        <lane id=":J02_18_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="5.25,189.00 5.25,211.00"/>
        <lane id=":J02_18_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="5.25,189.00 4.70,195.25 3.50,200.00 2.30,204.75 1.75,211.00"/>
        <lane id=":J02_18_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="1.75,189.00 1.75,211.00"/>
    </edge>
    <edge id=":J02_21" function="internal">
        <lane id=":J02_21_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="1.75,189.00 0.65,194.44 0.00,195.64"/>
        <lane id=":J02_21_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="1.75,189.00 0.95,194.58"/>
    </edge>
    <edge id=":J02_23" function="internal">
        <lane id=":J02_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="1.75,189.00 0.88,190.31"/>
    </edge>
    <edge id=":J02_35" function="internal">
        <lane id=":J02_35_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="0.00,195.64 -2.23,199.71 -6.32,203.68 -11.00,205.25"/>
    </edge>
    <edge id=":J02_36" function="internal">
        <lane id=":J02_36_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="0.95,194.58 -1.44,198.56 -5.42,200.95 -11.00,201.75"/>
    </edge>
    <edge id=":J02_37" function="internal">
        <lane id=":J02_37_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="0.88,190.31 0.00,190.75 -0.88,190.31 -1.75,189.00"/>
    </edge>
    <edge id=":J02_24" function="internal">
        <lane id=":J02_24_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="-11.00,194.75 -8.48,194.39 -6.69,193.31 -5.61,191.52 -5.25,189.00"/>
        <lane id=":J02_24_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="-11.00,194.75 -6.95,194.39 -4.06,193.31 -2.33,191.52 -1.75,189.00"/>
    </edge>
    <edge id=":J02_26" function="internal">
        <lane id=":J02_26_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-11.00,194.75 11.00,194.75"/>
        <lane id=":J02_26_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-11.00,194.75 -4.75,195.30 -0.00,196.50 4.75,197.70 11.00,198.25"/>
        <lane id=":J02_26_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-11.00,198.25 11.00,198.25"/>
    </edge>
    <edge id=":J02_29" function="internal">
        <lane id=":J02_29_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="-11.00,198.25 -5.56,199.35 -0.29,202.23 3.68,206.32 5.25,211.00"/>
        <lane id=":J02_29_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="-11.00,198.25 -5.42,199.05 -1.44,201.44 0.95,205.42 1.75,211.00"/>
    </edge>
    <edge id=":J02_31" function="internal">
        <lane id=":J02_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="-11.00,198.25 -9.69,199.12 -9.25,200.00 -9.69,200.88 -11.00,201.75"/>
    </edge>
    <edge id=":J03_0" function="internal">
        <lane id=":J03_0_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="-5.25,311.00 -5.61,308.48 -6.69,306.69 -8.48,305.61 -11.00,305.25"/>
        <lane id=":J03_0_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="-5.25,311.00 -5.61,306.95 -6.69,304.06 -8.48,302.33 -11.00,301.75"/>
    </edge>
    <edge id=":J03_2" function="internal">
        <lane id=":J03_2_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-5.25,311.00 -5.25,289.00"/>
        <lane id=":J03_2_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-5.25,311.00 -4.70,304.75 -3.50,300.00 -2.30,295.25 -1.75,289.00"/>
        <lane id=":J03_2_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-1.75,311.00 -1.75,289.00"/>
    </edge>
    <edge id=":J03_5" function="internal">
        <lane id=":J03_5_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="-1.75,311.00 -0.65,305.56 0.00,304.36"/>
        <lane id=":J03_5_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="-1.75,311.00 -0.95,305.42"/>
    </edge>
    <edge id=":J03_7" function="internal">
        <lane id=":J03_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="-1.75,311.00 -0.87,309.69"/>
    </edge>
    <edge id=":J03_32" function="internal">
        <lane id=":J03_32_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="0.00,304.36 2.23,300.29 6.32,296.32 11.00,294.75"/>
    </edge>
    <edge id=":J03_33" function="internal">
        <lane id=":J03_33_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="-0.95,305.42 1.44,301.44 5.42,299.05 11.00,298.25"/>
    </edge>
    <edge id=":J03_34" function="internal">
        <lane id=":J03_34_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="-0.87,309.69 0.00,309.25 0.87,309.69 1.75,311.00"/>
    </edge>
    <edge id=":J03_8" function="internal">
        <lane id=":J03_8_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="11.00,305.25 8.48,305.61 6.69,306.69 5.61,308.48 5.25,311.00"/>
        <lane id=":J03_8_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="11.00,305.25 6.95,305.61 4.06,306.69 2.33,308.48 1.75,311.00"/>
    </edge>
    <edge id=":J03_10" function="internal">
        <lane id=":J03_10_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="11.00,305.25 -11.00,305.25"/>
        <lane id=":J03_10_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="11.00,305.25 4.75,304.70 -0.00,303.50 -4.75,302.30 -11.00,301.75"/>
        <lane id=":J03_10_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="11.00,301.75 -11.00,301.75"/>
    </edge>
    <edge id=":J03_13" function="internal">
        <lane id=":J03_13_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="11.00,301.75 5.56,300.65 0.29,297.77 -3.68,293.68 -5.25,289.00"/>
        <lane id=":J03_13_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="11.00,301.75 5.42,300.95 1.44,298.56 -0.95,294.58 -1.75,289.00"/>
    </edge>
    <edge id=":J03_15" function="internal">
        <lane id=":J03_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="11.00,301.75 9.69,300.88 9.25,300.00 9.69,299.12 11.00,298.25"/>
    </edge>
    <edge id=":J03_16" function="internal">
        <lane id=":J03_16_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="5.25,289.00 5.61,291.52 6.69,293.31 8.48,294.39 11.00,294.75"/>
        <lane id=":J03_16_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="5.25,289.00 5.61,293.05 6.69,295.94 8.48,297.67 11.00,298.25"/>
    </edge>
    <edge id=":J03_18" function="internal">
        <lane id=":J03_18_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="5.25,289.00 5.25,311.00"/>
        <lane id=":J03_18_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="5.25,289.00 4.70,295.25 3.50,300.00 2.30,304.75 1.75,311.00"/>
        <lane id=":J03_18_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="1.75,289.00 1.75,311.00"/>
    </edge>
    <edge id=":J03_21" function="internal">
        <lane id=":J03_21_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="1.75,289.00 0.65,294.44 -0.00,295.64"/>
        <lane id=":J03_21_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="1.75,289.00 0.95,294.58"/>
    </edge>
    <edge id=":J03_23" function="internal">
        <lane id=":J03_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="1.75,289.00 0.88,290.31"/>
    </edge>
    <edge id=":J03_35" function="internal">
        <lane id=":J03_35_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="-0.00,295.64 -2.23,299.71 -6.32,303.68 -11.00,305.25"/>
    </edge>
    <edge id=":J03_36" function="internal">
        <lane id=":J03_36_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="0.95,294.58 -1.44,298.56 -5.42,300.95 -11.00,301.75"/>
    </edge>
    <edge id=":J03_37" function="internal">
        <lane id=":J03_37_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="0.88,290.31 0.00,290.75 -0.88,290.31 -1.75,289.00"/>
    </edge>
    <edge id=":J03_24" function="internal">
        <lane id=":J03_24_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="-11.00,294.75 -8.48,294.39 -6.69,293.31 -5.61,291.52 -5.25,289.00"/>
        <lane id=":J03_24_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="-11.00,294.75 -6.95,294.39 -4.06,293.31 -2.33,291.52 -1.75,289.00"/>
    </edge>
    <edge id=":J03_26" function="internal">
        <lane id=":J03_26_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-11.00,294.75 11.00,294.75"/>
        <lane id=":J03_26_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-11.00,294.75 -4.75,295.30 -0.00,296.50 4.75,297.70 11.00,298.25"/>
        <lane id=":J03_26_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="-11.00,298.25 11.00,298.25"/>
    </edge>
    <edge id=":J03_29" function="internal">
        <lane id=":J03_29_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="-11.00,298.25 -5.56,299.35 -0.29,302.23 3.68,306.32 5.25,311.00"/>
        <lane id=":J03_29_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="-11.00,298.25 -5.42,299.05 -1.44,301.44 0.95,305.42 1.75,311.00"/>
    </edge>
    <edge id=":J03_31" function="internal">
        <lane id=":J03_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="-11.00,298.25 -9.69,299.12 -9.25,300.00 -9.69,300.88 -11.00,301.75"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="94.75,11.00 94.39,8.48 93.31,6.69 91.52,5.61 89.00,5.25"/>
        <lane id=":J10_0_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="94.75,11.00 94.39,6.95 93.31,4.06 91.52,2.33 89.00,1.75"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="94.75,11.00 94.75,-11.00"/>
        <lane id=":J10_2_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="94.75,11.00 95.30,4.75 96.50,-0.00 97.70,-4.75 98.25,-11.00"/>
        <lane id=":J10_2_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="98.25,11.00 98.25,-11.00"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="98.25,11.00 99.35,5.56 100.00,4.36"/>
        <lane id=":J10_5_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="98.25,11.00 99.05,5.42"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="98.25,11.00 99.12,9.69"/>
    </edge>
    <edge id=":J10_32" function="internal">
        <lane id=":J10_32_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="100.00,4.36 102.23,0.29 106.32,-3.68 111.00,-5.25"/>
    </edge>
    <edge id=":J10_33" function="internal">
        <lane id=":J10_33_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="99.05,5.42 101.44,1.44 105.42,-0.95 111.00,-1.75"/>
    </edge>
    <edge id=":J10_34" function="internal">
        <lane id=":J10_34_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="99.12,9.69 100.00,9.25 100.88,9.69 101.75,11.00"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="111.00,5.25 108.48,5.61 106.69,6.69 105.61,8.48 105.25,11.00"/>
        <lane id=":J10_8_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="111.00,5.25 106.95,5.61 104.06,6.69 102.33,8.48 101.75,11.00"/>
    </edge>
    <edge id=":J10_10" function="internal">
        <lane id=":J10_10_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="111.00,5.25 89.00,5.25"/>
        <lane id=":J10_10_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="111.00,5.25 104.75,4.70 100.00,3.50 95.25,2.30 89.00,1.75"/>
        <lane id=":J10_10_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="111.00,1.75 89.00,1.75"/>
    </edge>
    <edge id=":J10_13" function="internal">
        <lane id=":J10_13_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="111.00,1.75 105.56,0.65 100.29,-2.23 96.32,-6.32 94.75,-11.00"/>
        <lane id=":J10_13_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="111.00,1.75 105.42,0.95 101.44,-1.44 99.05,-5.42 98.25,-11.00"/>
    </edge>
    <edge id=":J10_15" function="internal">
        <lane id=":J10_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="111.00,1.75 109.69,0.88 109.25,0.00 109.69,-0.88 111.00,-1.75"/>
    </edge>
    <edge id=":J10_16" function="internal">
        <lane id=":J10_16_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="105.25,-11.00 105.61,-8.48 106.69,-6.69 108.48,-5.61 111.00,-5.25"/>
        <lane id=":J10_16_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="105.25,-11.00 105.61,-6.95 106.69,-4.06 108.48,-2.33 111.00,-1.75"/>
    </edge>
    <edge id=":J10_18" function="internal">
        <lane id=":J10_18_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="105.25,-11.00 105.25,11.00"/>
        <lane id=":J10_18_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="105.25,-11.00 104.70,-4.75 103.50,-0.00 102.30,4.75 101.75,11.00"/>
        <lane id=":J10_18_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="101.75,-11.00 101.75,11.00"/>
    </edge>
    <edge id=":J10_21" function="internal">
        <lane id=":J10_21_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="101.75,-11.00 100.65,-5.56 100.00,-4.36"/>
        <lane id=":J10_21_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="101.75,-11.00 100.95,-5.42"/>
    </edge>
    <edge id=":J10_23" function="internal">
        <lane id=":J10_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="101.75,-11.00 100.88,-9.69"/>
    </edge>
    <edge id=":J10_35" function="internal">
        <lane id=":J10_35_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="100.00,-4.36 97.77,-0.29 93.68,3.68 89.00,5.25"/>
    </edge>
    <edge id=":J10_36" function="internal">
        <lane id=":J10_36_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="100.95,-5.42 98.56,-1.44 94.58,0.95 89.00,1.75"/>
    </edge>
    <edge id=":J10_37" function="internal">
        <lane id=":J10_37_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="100.88,-9.69 100.00,-9.25 99.12,-9.69 98.25,-11.00"/>
    </edge>
    <edge id=":J10_24" function="internal">
        <lane id=":J10_24_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="89.00,-5.25 91.52,-5.61 93.31,-6.69 94.39,-8.48 94.75,-11.00"/>
        <lane id=":J10_24_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="89.00,-5.25 93.05,-5.61 95.94,-6.69 97.67,-8.48 98.25,-11.00"/>
    </edge>
    <edge id=":J10_26" function="internal">
        <lane id=":J10_26_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="89.00,-5.25 111.00,-5.25"/>
        <lane id=":J10_26_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="89.00,-5.25 95.25,-4.70 100.00,-3.50 104.75,-2.30 111.00,-1.75"/>
        <lane id=":J10_26_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="89.00,-1.75 111.00,-1.75"/>
    </edge>
    <edge id=":J10_29" function="internal">
        <lane id=":J10_29_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="89.00,-1.75 94.44,-0.65 99.71,2.23 103.68,6.32 105.25,11.00"/>
        <lane id=":J10_29_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="89.00,-1.75 94.58,-0.95 98.56,1.44 100.95,5.42 101.75,11.00"/>
    </edge>
    <edge id=":J10_31" function="internal">
        <lane id=":J10_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="89.00,-1.75 90.31,-0.88 90.75,0.00 90.31,0.88 89.00,1.75"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="94.75,111.00 94.39,108.48 93.31,106.69 91.52,105.61 89.00,105.25"/>
        <lane id=":J11_0_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="94.75,111.00 94.39,106.95 93.31,104.06 91.52,102.33 89.00,101.75"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="94.75,111.00 94.75,89.00"/>
        <lane id=":J11_2_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="94.75,111.00 95.30,104.75 96.50,100.00 97.70,95.25 98.25,89.00"/>
        <lane id=":J11_2_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="98.25,111.00 98.25,89.00"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="98.25,111.00 99.35,105.56 100.00,104.36"/>
        <lane id=":J11_5_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="98.25,111.00 99.05,105.42"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="98.25,111.00 99.12,109.69"/>
    </edge>
    <edge id=":J11_32" function="internal">
        <lane id=":J11_32_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="100.00,104.36 102.23,100.29 106.32,96.32 111.00,94.75"/>
    </edge>
    <edge id=":J11_33" function="internal">
        <lane id=":J11_33_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="99.05,105.42 101.44,101.44 105.42,99.05 111.00,98.25"/>
    </edge>
    <edge id=":J11_34" function="internal">
        <lane id=":J11_34_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="99.12,109.69 100.00,109.25 100.88,109.69 101.75,111.00"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="111.00,105.25 108.48,105.61 106.69,106.69 105.61,108.48 105.25,111.00"/>
        <lane id=":J11_8_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="111.00,105.25 106.95,105.61 104.06,106.69 102.33,108.48 101.75,111.00"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="111.00,105.25 89.00,105.25"/>
        <lane id=":J11_10_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="111.00,105.25 104.75,104.70 100.00,103.50 95.25,102.30 89.00,101.75"/>
        <lane id=":J11_10_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="111.00,101.75 89.00,101.75"/>
    </edge>
    <edge id=":J11_13" function="internal">
        <lane id=":J11_13_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="111.00,101.75 105.56,100.65 100.29,97.77 96.32,93.68 94.75,89.00"/>
        <lane id=":J11_13_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="111.00,101.75 105.42,100.95 101.44,98.56 99.05,94.58 98.25,89.00"/>
    </edge>
    <edge id=":J11_15" function="internal">
        <lane id=":J11_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="111.00,101.75 109.69,100.88 109.25,100.00 109.69,99.12 111.00,98.25"/>
    </edge>
    <edge id=":J11_16" function="internal">
        <lane id=":J11_16_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="105.25,89.00 105.61,91.52 106.69,93.31 108.48,94.39 111.00,94.75"/>
        <lane id=":J11_16_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="105.25,89.00 105.61,93.05 106.69,95.94 108.48,97.67 111.00,98.25"/>
    </edge>
    <edge id=":J11_18" function="internal">
        <lane id=":J11_18_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="105.25,89.00 105.25,111.00"/>
        <lane id=":J11_18_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="105.25,89.00 104.70,95.25 103.50,100.00 102.30,104.75 101.75,111.00"/>
        <lane id=":J11_18_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="101.75,89.00 101.75,111.00"/>
    </edge>
    <edge id=":J11_21" function="internal">
        <lane id=":J11_21_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="101.75,89.00 100.65,94.44 100.00,95.64"/>
        <lane id=":J11_21_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="101.75,89.00 100.95,94.58"/>
    </edge>
    <edge id=":J11_23" function="internal">
        <lane id=":J11_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="101.75,89.00 100.88,90.31"/>
    </edge>
    <edge id=":J11_35" function="internal">
        <lane id=":J11_35_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="100.00,95.64 97.77,99.71 93.68,103.68 89.00,105.25"/>
    </edge>
    <edge id=":J11_36" function="internal">
        <lane id=":J11_36_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="100.95,94.58 98.56,98.56 94.58,100.95 89.00,101.75"/>
    </edge>
    <edge id=":J11_37" function="internal">
        <lane id=":J11_37_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="100.88,90.31 100.00,90.75 99.12,90.31 98.25,89.00"/>
    </edge>
    <edge id=":J11_24" function="internal">
        <lane id=":J11_24_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="89.00,94.75 91.52,94.39 93.31,93.31 94.39,91.52 94.75,89.00"/>
        <lane id=":J11_24_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="89.00,94.75 93.05,94.39 95.94,93.31 97.67,91.52 98.25,89.00"/>
    </edge>
    <edge id=":J11_26" function="internal">
        <lane id=":J11_26_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="89.00,94.75 111.00,94.75"/>
        <lane id=":J11_26_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="89.00,94.75 95.25,95.30 100.00,96.50 104.75,97.70 111.00,98.25"/>
        <lane id=":J11_26_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="89.00,98.25 111.00,98.25"/>
    </edge>
    <edge id=":J11_29" function="internal">
        <lane id=":J11_29_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="89.00,98.25 94.44,99.35 99.71,102.23 103.68,106.32 105.25,111.00"/>
        <lane id=":J11_29_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="89.00,98.25 94.58,99.05 98.56,101.44 100.95,105.42 101.75,111.00"/>
    </edge>
    <edge id=":J11_31" function="internal">
        <lane id=":J11_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="89.00,98.25 90.31,99.12 90.75,100.00 90.31,100.88 89.00,101.75"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="94.75,211.00 94.39,208.48 93.31,206.69 91.52,205.61 89.00,205.25"/>
        <lane id=":J12_0_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="94.75,211.00 94.39,206.95 93.31,204.06 91.52,202.33 89.00,201.75"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="94.75,211.00 94.75,189.00"/>
        <lane id=":J12_2_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="94.75,211.00 95.30,204.75 96.50,200.00 97.70,195.25 98.25,189.00"/>
        <lane id=":J12_2_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="98.25,211.00 98.25,189.00"/>
    </edge>
    <edge id=":J12_5" function="internal">
        <lane id=":J12_5_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="98.25,211.00 99.35,205.56 100.00,204.36"/>
        <lane id=":J12_5_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="98.25,211.00 99.05,205.42"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="98.25,211.00 99.12,209.69"/>
    </edge>
    <edge id=":J12_32" function="internal">
        <lane id=":J12_32_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="100.00,204.36 102.23,200.29 106.32,196.32 111.00,194.75"/>
    </edge>
    <edge id=":J12_33" function="internal">
        <lane id=":J12_33_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="99.05,205.42 101.44,201.44 105.42,199.05 111.00,198.25"/>
    </edge>
    <edge id=":J12_34" function="internal">
        <lane id=":J12_34_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="99.12,209.69 100.00,209.25 100.88,209.69 101.75,211.00"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="111.00,205.25 108.48,205.61 106.69,206.69 105.61,208.48 105.25,211.00"/>
        <lane id=":J12_8_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="111.00,205.25 106.95,205.61 104.06,206.69 102.33,208.48 101.75,211.00"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="111.00,205.25 89.00,205.25"/>
        <lane id=":J12_10_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="111.00,205.25 104.75,204.70 100.00,203.50 95.25,202.30 89.00,201.75"/>
        <lane id=":J12_10_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="111.00,201.75 89.00,201.75"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="111.00,201.75 105.56,200.65 100.29,197.77 96.32,193.68 94.75,189.00"/>
        <lane id=":J12_13_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="111.00,201.75 105.42,200.95 101.44,198.56 99.05,194.58 98.25,189.00"/>
    </edge>
    <edge id=":J12_15" function="internal">
        <lane id=":J12_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="111.00,201.75 109.69,200.88 109.25,200.00 109.69,199.12 111.00,198.25"/>
    </edge>
    <edge id=":J12_16" function="internal">
        <lane id=":J12_16_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="105.25,189.00 105.61,191.52 106.69,193.31 108.48,194.39 111.00,194.75"/>
        <lane id=":J12_16_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="105.25,189.00 105.61,193.05 106.69,195.94 108.48,197.67 111.00,198.25"/>
    </edge>
    <edge id=":J12_18" function="internal">
        <lane id=":J12_18_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="105.25,189.00 105.25,211.00"/>
        <lane id=":J12_18_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="105.25,189.00 104.70,195.25 103.50,200.00 102.30,204.75 101.75,211.00"/>
        <lane id=":J12_18_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="101.75,189.00 101.75,211.00"/>
    </edge>
    <edge id=":J12_21" function="internal">
        <lane id=":J12_21_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="101.75,189.00 100.65,194.44 100.00,195.64"/>
        <lane id=":J12_21_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="101.75,189.00 100.95,194.58"/>
    </edge>
    <edge id=":J12_23" function="internal">
        <lane id=":J12_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="101.75,189.00 100.88,190.31"/>
    </edge>
    <edge id=":J12_35" function="internal">
        <lane id=":J12_35_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="100.00,195.64 97.77,199.71 93.68,203.68 89.00,205.25"/>
    </edge>
    <edge id=":J12_36" function="internal">
        <lane id=":J12_36_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="100.95,194.58 98.56,198.56 94.58,200.95 89.00,201.75"/>
    </edge>
    <edge id=":J12_37" function="internal">
        <lane id=":J12_37_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="100.88,190.31 100.00,190.75 99.12,190.31 98.25,189.00"/>
    </edge>
    <edge id=":J12_24" function="internal">
        <lane id=":J12_24_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="89.00,194.75 91.52,194.39 93.31,193.31 94.39,191.52 94.75,189.00"/>
        <lane id=":J12_24_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="89.00,194.75 93.05,194.39 95.94,193.31 97.67,191.52 98.25,189.00"/>
    </edge>
    <edge id=":J12_26" function="internal">
        <lane id=":J12_26_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="89.00,194.75 111.00,194.75"/>
        <lane id=":J12_26_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="89.00,194.75 95.25,195.30 100.00,196.50 104.75,197.70 111.00,198.25"/>
        <lane id=":J12_26_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="89.00,198.25 111.00,198.25"/>
    </edge>
    <edge id=":J12_29" function="internal">
        <lane id=":J12_29_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="89.00,198.25 94.44,199.35 99.71,202.23 103.68,206.32 105.25,211.00"/>
        <lane id=":J12_29_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="89.00,198.25 94.58,199.05 98.56,201.44 100.95,205.42 101.75,211.00"/>
    </edge>
    <edge id=":J12_31" function="internal">
        <lane id=":J12_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="89.00,198.25 90.31,199.12 90.75,200.00 90.31,200.88 89.00,201.75"/>
    </edge>
    <edge id=":J13_0" function="internal">
        <lane id=":J13_0_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="94.75,311.00 94.39,308.48 93.31,306.69 91.52,305.61 89.00,305.25"/>
        <lane id=":J13_0_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="94.75,311.00 94.39,306.95 93.31,304.06 91.52,302.33 89.00,301.75"/>
    </edge>
    <edge id=":J13_2" function="internal">
        <lane id=":J13_2_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="94.75,311.00 94.75,289.00"/>
        <lane id=":J13_2_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="94.75,311.00 95.30,304.75 96.50,300.00 97.70,295.25 98.25,289.00"/>
        <lane id=":J13_2_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="98.25,311.00 98.25,289.00"/>
    </edge>
    <edge id=":J13_5" function="internal">
        <lane id=":J13_5_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="98.25,311.00 99.35,305.56 100.00,304.36"/>
        <lane id=":J13_5_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="98.25,311.00 99.05,305.42"/>
    </edge>
    <edge id=":J13_7" function="internal">
        <lane id=":J13_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="98.25,311.00 99.12,309.69"/>
    </edge>
    <edge id=":J13_32" function="internal">
        <lane id=":J13_32_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="100.00,304.36 102.23,300.29 106.32,296.32 111.00,294.75"/>
    </edge>
    <edge id=":J13_33" function="internal">
        <lane id=":J13_33_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="99.05,305.42 101.44,301.44 105.42,299.05 111.00,298.25"/>
    </edge>
    <edge id=":J13_34" function="internal">
        <lane id=":J13_34_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="99.12,309.69 100.00,309.25 100.88,309.69 101.75,311.00"/>
    </edge>
    <edge id=":J13_8" function="internal">
        <lane id=":J13_8_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="111.00,305.25 108.48,305.61 106.69,306.69 105.61,308.48 105.25,311.00"/>
        <lane id=":J13_8_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="111.00,305.25 106.95,305.61 104.06,306.69 102.33,308.48 101.75,311.00"/>
    </edge>
    <edge id=":J13_10" function="internal">
        <lane id=":J13_10_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="111.00,305.25 89.00,305.25"/>
        <lane id=":J13_10_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="111.00,305.25 104.75,304.70 100.00,303.50 95.25,302.30 89.00,301.75"/>
        <lane id=":J13_10_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="111.00,301.75 89.00,301.75"/>
    </edge>
    <edge id=":J13_13" function="internal">
        <lane id=":J13_13_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="111.00,301.75 105.56,300.65 100.29,297.77 96.32,293.68 94.75,289.00"/>
        <lane id=":J13_13_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="111.00,301.75 105.42,300.95 101.44,298.56 99.05,294.58 98.25,289.00"/>
    </edge>
    <edge id=":J13_15" function="internal">
        <lane id=":J13_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="111.00,301.75 109.69,300.88 109.25,300.00 109.69,299.12 111.00,298.25"/>
    </edge>
    <edge id=":J13_16" function="internal">
        <lane id=":J13_16_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="105.25,289.00 105.61,291.52 106.69,293.31 108.48,294.39 111.00,294.75"/>
        <lane id=":J13_16_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="105.25,289.00 105.61,293.05 106.69,295.94 108.48,297.67 111.00,298.25"/>
    </edge>
    <edge id=":J13_18" function="internal">
        <lane id=":J13_18_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="105.25,289.00 105.25,311.00"/>
        <lane id=":J13_18_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="105.25,289.00 104.70,295.25 103.50,300.00 102.30,304.75 101.75,311.00"/>
        <lane id=":J13_18_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="101.75,289.00 101.75,311.00"/>
    </edge>
    <edge id=":J13_21" function="internal">
        <lane id=":J13_21_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="101.75,289.00 100.65,294.44 100.00,295.64"/>
        <lane id=":J13_21_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="101.75,289.00 100.95,294.58"/>
    </edge>
    <edge id=":J13_23" function="internal">
        <lane id=":J13_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="101.75,289.00 100.88,290.31"/>
    </edge>
    <edge id=":J13_35" function="internal">
        <lane id=":J13_35_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="100.00,295.64 97.77,299.71 93.68,303.68 89.00,305.25"/>
    </edge>
    <edge id=":J13_36" function="internal">
        <lane id=":J13_36_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="100.95,294.58 98.56,298.56 94.58,300.95 89.00,301.75"/>
    </edge>
    <edge id=":J13_37" function="internal">
        <lane id=":J13_37_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="100.88,290.31 100.00,290.75 99.12,290.31 98.25,289.00"/>
    </edge>
    <edge id=":J13_24" function="internal">
        <lane id=":J13_24_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="89.00,294.75 91.52,294.39 93.31,293.31 94.39,291.52 94.75,289.00"/>
        <lane id=":J13_24_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="89.00,294.75 93.05,294.39 95.94,293.31 97.67,291.52 98.25,289.00"/>
    </edge>
    <edge id=":J13_26" function="internal">
        <lane id=":J13_26_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="89.00,294.75 111.00,294.75"/>
        <lane id=":J13_26_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="89.00,294.75 95.25,295.30 100.00,296.50 104.75,297.70 111.00,298.25"/>
        <lane id=":J13_26_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="89.00,298.25 111.00,298.25"/>
    </edge>
    <edge id=":J13_29" function="internal">
        <lane id=":J13_29_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="89.00,298.25 94.44,299.35 99.71,302.23 103.68,306.32 105.25,311.00"/>
        <lane id=":J13_29_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="89.00,298.25 94.58,299.05 98.56,301.44 100.95,305.42 101.75,311.00"/>
    </edge>
    <edge id=":J13_31" function="internal">
        <lane id=":J13_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="89.00,298.25 90.31,299.12 90.75,300.00 90.31,300.88 89.00,301.75"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="194.75,11.00 194.39,8.48 193.31,6.69 191.52,5.61 189.00,5.25"/>
        <lane id=":J20_0_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="194.75,11.00 194.39,6.95 193.31,4.06 191.52,2.33 189.00,1.75"/>
    </edge>
    <edge id=":J20_2" function="internal">
        <lane id=":J20_2_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="194.75,11.00 194.75,-11.00"/>
        <lane id=":J20_2_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="194.75,11.00 195.30,4.75 196.50,-0.00 197.70,-4.75 198.25,-11.00"/>
        <lane id=":J20_2_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="198.25,11.00 198.25,-11.00"/>
    </edge>
    <edge id=":J20_5" function="internal">
        <lane id=":J20_5_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="198.25,11.00 199.35,5.56 200.00,4.36"/>
        <lane id=":J20_5_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="198.25,11.00 199.05,5.42"/>
    </edge>
    <edge id=":J20_7" function="internal">
        <lane id=":J20_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="198.25,11.00 199.12,9.69"/>
    </edge>
    <edge id=":J20_32" function="internal">
        <lane id=":J20_32_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="200.00,4.36 202.23,0.29 206.32,-3.68 211.00,-5.25"/>
    </edge>
    <edge id=":J20_33" function="internal">
        <lane id=":J20_33_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="199.05,5.42 201.44,1.44 205.42,-0.95 211.00,-1.75"/>
    </edge>
    <edge id=":J20_34" function="internal">
        <lane id=":J20_34_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="199.12,9.69 200.00,9.25 200.88,9.69 201.75,11.00"/>
    </edge>
    <edge id=":J20_8" function="internal">
        <lane id=":J20_8_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="211.00,5.25 208.48,5.61 206.69,6.69 205.61,8.48 205.25,11.00"/>
        <lane id=":J20_8_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="211.00,5.25 206.95,5.61 204.06,6.69 202.33,8.48 201.75,11.00"/>
    </edge>
    <edge id=":J20_10" function="internal">
        <lane id=":J20_10_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="211.00,5.25 189.00,5.25"/>
        <lane id=":J20_10_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="211.00,5.25 204.75,4.70 200.00,3.50 195.25,2.30 189.00,1.75"/>
        <lane id=":J20_10_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="211.00,1.75 189.00,1.75"/>
    </edge>
    <edge id=":J20_13" function="internal">
        <lane id=":J20_13_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="211.00,1.75 205.56,0.65 200.29,-2.23 196.32,-6.32 194.75,-11.00"/>
        <lane id=":J20_13_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="211.00,1.75 205.42,0.95 201.44,-1.44 199.05,-5.42 198.25,-11.00"/>
    </edge>
    <edge id=":J20_15" function="internal">
        <lane id=":J20_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="211.00,1.75 209.69,0.88 209.25,0.00 209.69,-0.88 211.00,-1.75"/>
    </edge>
    <edge id=":J20_16" function="internal">
        <lane id=":J20_16_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="205.25,-11.00 205.61,-8.48 206.69,-6.69 208.48,-5.61 211.00,-5.25"/>
        <lane id=":J20_16_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="205.25,-11.00 205.61,-6.95 206.69,-4.06 208.48,-2.33 211.00,-1.75"/>
    </edge>
    <edge id=":J20_18" function="internal">
        <lane id=":J20_18_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="205.25,-11.00 205.25,11.00"/>
        <lane id=":J20_18_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="205.25,-11.00 204.70,-4.75 203.50,-0.00 202.30,4.75 201.75,11.00"/>
        <lane id=":J20_18_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="201.75,-11.00 201.75,11.00"/>
    </edge>
    <edge id=":J20_21" function="internal">
        <lane id=":J20_21_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="201.75,-11.00 200.65,-5.56 200.00,-4.36"/>
        <lane id=":J20_21_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="201.75,-11.00 200.95,-5.42"/>
    </edge>
    <edge id=":J20_23" function="internal">
        <lane id=":J20_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="201.75,-11.00 200.88,-9.69"/>
    </edge>
    <edge id=":J20_35" function="internal">
        <lane id=":J20_35_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="200.00,-4.36 197.77,-0.29 193.68,3.68 189.00,5.25"/>
    </edge>
    <edge id=":J20_36" function="internal">
        <lane id=":J20_36_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="200.95,-5.42 198.56,-1.44 194.58,0.95 189.00,1.75"/>
    </edge>
    <edge id=":J20_37" function="internal">
        <lane id=":J20_37_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="200.88,-9.69 200.00,-9.25 199.12,-9.69 198.25,-11.00"/>
    </edge>
    <edge id=":J20_24" function="internal">
        <lane id=":J20_24_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="189.00,-5.25 191.52,-5.61 193.31,-6.69 194.39,-8.48 194.75,-11.00"/>
        <lane id=":J20_24_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="189.00,-5.25 193.05,-5.61 195.94,-6.69 197.67,-8.48 198.25,-11.00"/>
    </edge>
    <edge id=":J20_26" function="internal">
        <lane id=":J20_26_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="189.00,-5.25 211.00,-5.25"/>
        <lane id=":J20_26_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="189.00,-5.25 195.25,-4.70 200.00,-3.50 204.75,-2.30 211.00,-1.75"/>
        <lane id=":J20_26_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="189.00,-1.75 211.00,-1.75"/>
    </edge>
    <edge id=":J20_29" function="internal">
        <lane id=":J20_29_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="189.00,-1.75 194.44,-0.65 199.71,2.23 203.68,6.32 205.25,11.00"/>
        <lane id=":J20_29_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="189.00,-1.75 194.58,-0.95 198.56,1.44 200.95,5.42 201.75,11.00"/>
    </edge>
    <edge id=":J20_31" function="internal">
        <lane id=":J20_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="189.00,-1.75 190.31,-0.88 190.75,0.00 190.31,0.88 189.00,1.75"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="194.75,111.00 194.39,108.48 193.31,106.69 191.52,105.61 189.00,105.25"/>
        <lane id=":J21_0_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="194.75,111.00 194.39,106.95 193.31,104.06 191.52,102.33 189.00,101.75"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="194.75,111.00 194.75,89.00"/>
        <lane id=":J21_2_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="194.75,111.00 195.30,104.75 196.50,100.00 197.70,95.25 198.25,89.00"/>
        <lane id=":J21_2_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="198.25,111.00 198.25,89.00"/>
    </edge>
    <edge id=":J21_5" function="internal">
        <lane id=":J21_5_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="198.25,111.00 199.35,105.56 200.00,104.36"/>
        <lane id=":J21_5_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="198.25,111.00 199.05,105.42"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="198.25,111.00 199.12,109.69"/>
    </edge>
    <edge id=":J21_32" function="internal">
        <lane id=":J21_32_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="200.00,104.36 202.23,100.29 206.32,96.32 211.00,94.75"/>
    </edge>
    <edge id=":J21_33" function="internal">
        <lane id=":J21_33_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="199.05,105.42 201.44,101.44 205.42,99.05 211.00,98.25"/>
    </edge>
    <edge id=":J21_34" function="internal">
        <lane id=":J21_34_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="199.12,109.69 200.00,109.25 200.88,109.69 201.75,111.00"/>
    </edge>
    <edge id=":J21_8" function="internal">
        <lane id=":J21_8_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="211.00,105.25 208.48,105.61 206.69,106.69 205.61,108.48 205.25,111.00"/>
        <lane id=":J21_8_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="211.00,105.25 206.95,105.61 204.06,106.69 202.33,108.48 201.75,111.00"/>
    </edge>
    <edge id=":J21_10" function="internal">
        <lane id=":J21_10_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="211.00,105.25 189.00,105.25"/>
        <lane id=":J21_10_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="211.00,105.25 204.75,104.70 200.00,103.50 195.25,102.30 189.00,101.75"/>
        <lane id=":J21_10_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="211.00,101.75 189.00,101.75"/>
    </edge>
    <edge id=":J21_13" function="internal">
        <lane id=":J21_13_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="211.00,101.75 205.56,100.65 200.29,97.77 196.32,93.68 194.75,89.00"/>
        <lane id=":J21_13_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="211.00,101.75 205.42,100.95 201.44,98.56 199.05,94.58 198.25,89.00"/>
    </edge>
    <edge id=":J21_15" function="internal">
        <lane id=":J21_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="211.00,101.75 209.69,100.88 209.25,100.00 209.69,99.12 211.00,98.25"/>
    </edge>
    <edge id=":J21_16" function="internal">
        <lane id=":J21_16_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="205.25,89.00 205.61,91.52 206.69,93.31 208.48,94.39 211.00,94.75"/>
        <lane id=":J21_16_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="205.25,89.00 205.61,93.05 206.69,95.94 208.48,97.67 211.00,98.25"/>
    </edge>
    <edge id=":J21_18" function="internal">
        <lane id=":J21_18_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="205.25,89.00 205.25,111.00"/>
        <lane id=":J21_18_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="205.25,89.00 204.70,95.25 203.50,100.00 202.30,104.75 201.75,111.00"/>
        <lane id=":J21_18_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="201.75,89.00 201.75,111.00"/>
    </edge>
    <edge id=":J21_21" function="internal">
        <lane id=":J21_21_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="201.75,89.00 200.65,94.44 200.00,95.64"/>
        <lane id=":J21_21_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="201.75,89.00 200.95,94.58"/>
    </edge>
    <edge id=":J21_23" function="internal">
        <lane id=":J21_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="201.75,89.00 200.88,90.31"/>
    </edge>
    <edge id=":J21_35" function="internal">
        <lane id=":J21_35_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="200.00,95.64 197.77,99.71 193.68,103.68 189.00,105.25"/>
    </edge>
    <edge id=":J21_36" function="internal">
        <lane id=":J21_36_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="200.95,94.58 198.56,98.56 194.58,100.95 189.00,101.75"/>
    </edge>
    <edge id=":J21_37" function="internal">
        <lane id=":J21_37_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="200.88,90.31 200.00,90.75 199.12,90.31 198.25,89.00"/>
    </edge>
    <edge id=":J21_24" function="internal">
        <lane id=":J21_24_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="189.00,94.75 191.52,94.39 193.31,93.31 194.39,91.52 194.75,89.00"/>
        <lane id=":J21_24_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="189.00,94.75 193.05,94.39 195.94,93.31 197.67,91.52 198.25,89.00"/>
    </edge>
    <edge id=":J21_26" function="internal">
        <lane id=":J21_26_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="189.00,94.75 211.00,94.75"/>
        <lane id=":J21_26_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="189.00,94.75 195.25,95.30 200.00,96.50 204.75,97.70 211.00,98.25"/>
        <lane id=":J21_26_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="189.00,98.25 211.00,98.25"/>
    </edge>
    <edge id=":J21_29" function="internal">
        <lane id=":J21_29_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="189.00,98.25 194.44,99.35 199.71,102.23 203.68,106.32 205.25,111.00"/>
        <lane id=":J21_29_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="189.00,98.25 194.58,99.05 198.56,101.44 200.95,105.42 201.75,111.00"/>
    </edge>
    <edge id=":J21_31" function="internal">
        <lane id=":J21_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="189.00,98.25 190.31,99.12 190.75,100.00 190.31,100.88 189.00,101.75"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="194.75,211.00 194.39,208.48 193.31,206.69 191.52,205.61 189.00,205.25"/>
        <lane id=":J22_0_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="194.75,211.00 194.39,206.95 193.31,204.06 191.52,202.33 189.00,201.75"/>
    </edge>
    <edge id=":J22_2" function="internal">
        <lane id=":J22_2_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="194.75,211.00 194.75,189.00"/>
        <lane id=":J22_2_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="194.75,211.00 195.30,204.75 196.50,200.00 197.70,195.25 198.25,189.00"/>
        <lane id=":J22_2_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="198.25,211.00 198.25,189.00"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="198.25,211.00 199.35,205.56 200.00,204.36"/>
        <lane id=":J22_5_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="198.25,211.00 199.05,205.42"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="198.25,211.00 199.12,209.69"/>
    </edge>
    <edge id=":J22_32" function="internal">
        <lane id=":J22_32_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="200.00,204.36 202.23,200.29 206.32,196.32 211.00,194.75"/>
    </edge>
    <edge id=":J22_33" function="internal">
        <lane id=":J22_33_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="199.05,205.42 201.44,201.44 205.42,199.05 211.00,198.25"/>
    </edge>
    <edge id=":J22_34" function="internal">
        <lane id=":J22_34_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="199.12,209.69 200.00,209.25 200.88,209.69 201.75,211.00"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="211.00,205.25 208.48,205.61 206.69,206.69 205.61,208.48 205.25,211.00"/>
        <lane id=":J22_8_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="211.00,205.25 206.95,205.61 204.06,206.69 202.33,208.48 201.75,211.00"/>
    </edge>
    <edge id=":J22_10" function="internal">
        <lane id=":J22_10_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="211.00,205.25 189.00,205.25"/>
        <lane id=":J22_10_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="211.00,205.25 204.75,204.70 200.00,203.50 195.25,202.30 189.00,201.75"/>
        <lane id=":J22_10_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="211.00,201.75 189.00,201.75"/>
    </edge>
    <edge id=":J22_13" function="internal">
        <lane id=":J22_13_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="211.00,201.75 205.56,200.65 200.29,197.77 196.32,193.68 194.75,189.00"/>
        <lane id=":J22_13_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="211.00,201.75 205.42,200.95 201.44,198.56 199.05,194.58 198.25,189.00"/>
    </edge>
    <edge id=":J22_15" function="internal">
        <lane id=":J22_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="211.00,201.75 209.69,200.88 209.25,200.00 209.69,199.12 211.00,198.25"/>
    </edge>
    <edge id=":J22_16" function="internal">
        <lane id=":J22_16_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="205.25,189.00 205.61,191.52 206.69,193.31 208.48,194.39 211.00,194.75"/>
        <lane id=":J22_16_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="205.25,189.00 205.61,193.05 206.69,195.94 208.48,197.67 211.00,198.25"/>
    </edge>
    <edge id=":J22_18" function="internal">
        <lane id=":J22_18_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="205.25,189.00 205.25,211.00"/>
        <lane id=":J22_18_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="205.25,189.00 204.70,195.25 203.50,200.00 202.30,204.75 201.75,211.00"/>
        <lane id=":J22_18_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="201.75,189.00 201.75,211.00"/>
    </edge>
    <edge id=":J22_21" function="internal">
        <lane id=":J22_21_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="201.75,189.00 200.65,194.44 200.00,195.64"/>
        <lane id=":J22_21_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="201.75,189.00 200.95,194.58"/>
    </edge>
    <edge id=":J22_23" function="internal">
        <lane id=":J22_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="201.75,189.00 200.88,190.31"/>
    </edge>
    <edge id=":J22_35" function="internal">
        <lane id=":J22_35_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="200.00,195.64 197.77,199.71 193.68,203.68 189.00,205.25"/>
    </edge>
    <edge id=":J22_36" function="internal">
        <lane id=":J22_36_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="200.95,194.58 198.56,198.56 194.58,200.95 189.00,201.75"/>
    </edge>
    <edge id=":J22_37" function="internal">
        <lane id=":J22_37_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="200.88,190.31 200.00,190.75 199.12,190.31 198.25,189.00"/>
    </edge>
    <edge id=":J22_24" function="internal">
        <lane id=":J22_24_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="189.00,194.75 191.52,194.39 193.31,193.31 194.39,191.52 194.75,189.00"/>
        <lane id=":J22_24_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="189.00,194.75 193.05,194.39 195.94,193.31 197.67,191.52 198.25,189.00"/>
    </edge>
    <edge id=":J22_26" function="internal">
        <lane id=":J22_26_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="189.00,194.75 211.00,194.75"/>
        <lane id=":J22_26_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="189.00,194.75 195.25,195.30 200.00,196.50 204.75,197.70 211.00,198.25"/>
        <lane id=":J22_26_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="189.00,198.25 211.00,198.25"/>
    </edge>
    <edge id=":J22_29" function="internal">
        <lane id=":J22_29_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="189.00,198.25 194.44,199.35 199.71,202.23 203.68,206.32 205.25,211.00"/>
        <lane id=":J22_29_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="189.00,198.25 194.58,199.05 198.56,201.44 200.95,205.42 201.75,211.00"/>
    </edge>
    <edge id=":J22_31" function="internal">
        <lane id=":J22_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="189.00,198.25 190.31,199.12 190.75,200.00 190.31,200.88 189.00,201.75"/>
    </edge>
    <edge id=":J23_0" function="internal">
        <lane id=":J23_0_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="194.75,311.00 194.39,308.48 193.31,306.69 191.52,305.61 189.00,305.25"/>
        <lane id=":J23_0_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="194.75,311.00 194.39,306.95 193.31,304.06 191.52,302.33 189.00,301.75"/>
    </edge>
    <edge id=":J23_2" function="internal">
        <lane id=":J23_2_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="194.75,311.00 194.75,289.00"/>
        <lane id=":J23_2_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="194.75,311.00 195.30,304.75 196.50,300.00 197.70,295.25 198.25,289.00"/>
        <lane id=":J23_2_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="198.25,311.00 198.25,289.00"/>
    </edge>
    <edge id=":J23_5" function="internal">
        <lane id=":J23_5_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="198.25,311.00 199.35,305.56 200.00,304.36"/>
        <lane id=":J23_5_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="198.25,311.00 199.05,305.42"/>
    </edge>
    <edge id=":J23_7" function="internal">
        <lane id=":J23_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="198.25,311.00 199.12,309.69"/>
    </edge>
    <edge id=":J23_32" function="internal">
        <lane id=":J23_32_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="200.00,304.36 202.23,300.29 206.32,296.32 211.00,294.75"/>
    </edge>
    <edge id=":J23_33" function="internal">
        <lane id=":J23_33_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="199.05,305.42 201.44,301.44 205.42,299.05 211.00,298.25"/>
    </edge>
    <edge id=":J23_34" function="internal">
        <lane id=":J23_34_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="199.12,309.69 200.00,309.25 200.88,309.69 201.75,311.00"/>
    </edge>
    <edge id=":J23_8" function="internal">
        <lane id=":J23_8_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="211.00,305.25 208.48,305.61 206.69,306.69 205.61,308.48 205.25,311.00"/>
        <lane id=":J23_8_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="211.00,305.25 206.95,305.61 204.06,306.69 202.33,308.48 201.75,311.00"/>
    </edge>
    <edge id=":J23_10" function="internal">
        <lane id=":J23_10_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="211.00,305.25 189.00,305.25"/>
        <lane id=":J23_10_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="211.00,305.25 204.75,304.70 200.00,303.50 195.25,302.30 189.00,301.75"/>
        <lane id=":J23_10_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="211.00,301.75 189.00,301.75"/>
    </edge>
    <edge id=":J23_13" function="internal">
        <lane id=":J23_13_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="211.00,301.75 205.56,300.65 200.29,297.77 196.32,293.68 194.75,289.00"/>
        <lane id=":J23_13_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="211.00,301.75 205.42,300.95 201.44,298.56 199.05,294.58 198.25,289.00"/>
    </edge>
    <edge id=":J23_15" function="internal">
        <lane id=":J23_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="211.00,301.75 209.69,300.88 209.25,300.00 209.69,299.12 211.00,298.25"/>
    </edge>
    <edge id=":J23_16" function="internal">
        <lane id=":J23_16_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="205.25,289.00 205.61,291.52 206.69,293.31 208.48,294.39 211.00,294.75"/>
        <lane id=":J23_16_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="205.25,289.00 205.61,293.05 206.69,295.94 208.48,297.67 211.00,298.25"/>
    </edge>
    <edge id=":J23_18" function="internal">
        <lane id=":J23_18_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="205.25,289.00 205.25,311.00"/>
        <lane id=":J23_18_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="205.25,289.00 204.70,295.25 203.50,300.00 202.30,304.75 201.75,311.00"/>
        <lane id=":J23_18_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="201.75,289.00 201.75,311.00"/>
    </edge>
    <edge id=":J23_21" function="internal">
        <lane id=":J23_21_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="201.75,289.00 200.65,294.44 200.00,295.64"/>
        <lane id=":J23_21_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="201.75,289.00 200.95,294.58"/>
    </edge>
    <edge id=":J23_23" function="internal">
        <lane id=":J23_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="201.75,289.00 200.88,290.31"/>
    </edge>
    <edge id=":J23_35" function="internal">
        <lane id=":J23_35_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="200.00,295.64 197.77,299.71 193.68,303.68 189.00,305.25"/>
    </edge>
    <edge id=":J23_36" function="internal">
        <lane id=":J23_36_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="200.95,294.58 198.56,298.56 194.58,300.95 189.00,301.75"/>
    </edge>
    <edge id=":J23_37" function="internal">
        <lane id=":J23_37_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="200.88,290.31 200.00,290.75 199.12,290.31 198.25,289.00"/>
    </edge>
    <edge id=":J23_24" function="internal">
        <lane id=":J23_24_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="189.00,294.75 191.52,294.39 193.31,293.31 194.39,291.52 194.75,289.00"/>
        <lane id=":J23_24_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="189.00,294.75 193.05,294.39 195.94,293.31 197.67,291.52 198.25,289.00"/>
    </edge>
    <edge id=":J23_26" function="internal">
        <lane id=":J23_26_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="189.00,294.75 211.00,294.75"/>
        <lane id=":J23_26_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="189.00,294.75 195.25,295.30 200.00,296.50 204.75,297.70 211.00,298.25"/>
        <lane id=":J23_26_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="189.00,298.25 211.00,298.25"/>
    </edge>
    <edge id=":J23_29" function="internal">
        <lane id=":J23_29_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="189.00,298.25 194.44,299.35 199.71,302.23 203.68,306.32 205.25,311.00"/>
        <lane id=":J23_29_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="189.00,298.25 194.58,299.05 198.56,301.44 200.95,305.42 201.75,311.00"/>
    </edge>
    <edge id=":J23_31" function="internal">
        <lane id=":J23_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="189.00,298.25 190.31,299.12 190.75,300.00 190.31,300.88 189.00,301.75"/>
    </edge>
    <edge id=":J30_0" function="internal">
        <lane id=":J30_0_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="294.75,11.00 294.39,8.48 293.31,6.69 291.52,5.61 289.00,5.25"/>
        <lane id=":J30_0_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="294.75,11.00 294.39,6.95 293.31,4.06 291.52,2.33 289.00,1.75"/>
    </edge>
    <edge id=":J30_2" function="internal">
        <lane id=":J30_2_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="294.75,11.00 294.75,-11.00"/>
        <lane id=":J30_2_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="294.75,11.00 295.30,4.75 296.50,-0.00 297.70,-4.75 298.25,-11.00"/>
        <lane id=":J30_2_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="298.25,11.00 298.25,-11.00"/>
    </edge>
    <edge id=":J30_5" function="internal">
        <lane id=":J30_5_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="298.25,11.00 299.35,5.56 300.00,4.36"/>
        <lane id=":J30_5_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="298.25,11.00 299.05,5.42"/>
    </edge>
    <edge id=":J30_7" function="internal">
        <lane id=":J30_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="298.25,11.00 299.12,9.69"/>
    </edge>
    <edge id=":J30_32" function="internal">
        <lane id=":J30_32_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="300.00,4.36 302.23,0.29 306.32,-3.68 311.00,-5.25"/>
    </edge>
    <edge id=":J30_33" function="internal">
        <lane id=":J30_33_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="299.05,5.42 301.44,1.44 305.42,-0.95 311.00,-1.75"/>
    </edge>
    <edge id=":J30_34" function="internal">
        <lane id=":J30_34_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="299.12,9.69 300.00,9.25 300.88,9.69 301.75,11.00"/>
    </edge>
    <edge id=":J30_8" function="internal">
        <lane id=":J30_8_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="311.00,5.25 308.48,5.61 306.69,6.69 305.61,8.48 305.25,11.00"/>
        <lane id=":J30_8_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="311.00,5.25 306.95,5.61 304.06,6.69 302.33,8.48 301.75,11.00"/>
    </edge>
    <edge id=":J30_10" function="internal">
        <lane id=":J30_10_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="311.00,5.25 289.00,5.25"/>
        <lane id=":J30_10_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="311.00,5.25 304.75,4.70 300.00,3.50 295.25,2.30 289.00,1.75"/>
        <lane id=":J30_10_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="311.00,1.75 289.00,1.75"/>
    </edge>
    <edge id=":J30_13" function="internal">
        <lane id=":J30_13_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="311.00,1.75 305.56,0.65 300.29,-2.23 296.32,-6.32 294.75,-11.00"/>
        <lane id=":J30_13_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="311.00,1.75 305.42,0.95 301.44,-1.44 299.05,-5.42 298.25,-11.00"/>
    </edge>
    <edge id=":J30_15" function="internal">
        <lane id=":J30_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="311.00,1.75 309.69,0.87 309.25,0.00 309.69,-0.87 311.00,-1.75"/>
    </edge>
    <edge id=":J30_16" function="internal">
        <lane id=":J30_16_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="305.25,-11.00 305.61,-8.48 306.69,-6.69 308.48,-5.61 311.00,-5.25"/>
        <lane id=":J30_16_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="305.25,-11.00 305.61,-6.95 306.69,-4.06 308.48,-2.33 311.00,-1.75"/>
    </edge>
    <edge id=":J30_18" function="internal">
        <lane id=":J30_18_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="305.25,-11.00 305.25,11.00"/>
        <lane id=":J30_18_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="305.25,-11.00 304.70,-4.75 303.50,-0.00 302.30,4.75 301.75,11.00"/>
        <lane id=":J30_18_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="301.75,-11.00 301.75,11.00"/>
    </edge>
    <edge id=":J30_21" function="internal">
        <lane id=":J30_21_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="301.75,-11.00 300.65,-5.56 300.00,-4.36"/>
        <lane id=":J30_21_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="301.75,-11.00 300.95,-5.42"/>
    </edge>
    <edge id=":J30_23" function="internal">
        <lane id=":J30_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="301.75,-11.00 300.88,-9.69"/>
    </edge>
    <edge id=":J30_35" function="internal">
        <lane id=":J30_35_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="300.00,-4.36 297.77,-0.29 293.68,3.68 289.00,5.25"/>
    </edge>
    <edge id=":J30_36" function="internal">
        <lane id=":J30_36_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="300.95,-5.42 298.56,-1.44 294.58,0.95 289.00,1.75"/>
    </edge>
    <edge id=":J30_37" function="internal">
        <lane id=":J30_37_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="300.88,-9.69 300.00,-9.25 299.12,-9.69 298.25,-11.00"/>
    </edge>
    <edge id=":J30_24" function="internal">
        <lane id=":J30_24_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="289.00,-5.25 291.52,-5.61 293.31,-6.69 294.39,-8.48 294.75,-11.00"/>
        <lane id=":J30_24_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="289.00,-5.25 293.05,-5.61 295.94,-6.69 297.67,-8.48 298.25,-11.00"/>
    </edge>
    <edge id=":J30_26" function="internal">
        <lane id=":J30_26_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="289.00,-5.25 311.00,-5.25"/>
        <lane id=":J30_26_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="289.00,-5.25 295.25,-4.70 300.00,-3.50 304.75,-2.30 311.00,-1.75"/>
        <lane id=":J30_26_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="289.00,-1.75 311.00,-1.75"/>
    </edge>
    <edge id=":J30_29" function="internal">
        <lane id=":J30_29_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="289.00,-1.75 294.44,-0.65 299.71,2.23 303.68,6.32 305.25,11.00"/>
        <lane id=":J30_29_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="289.00,-1.75 294.58,-0.95 298.56,1.44 300.95,5.42 301.75,11.00"/>
    </edge>
    <edge id=":J30_31" function="internal">
        <lane id=":J30_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="289.00,-1.75 290.31,-0.88 290.75,0.00 290.31,0.88 289.00,1.75"/>
    </edge>
    <edge id=":J31_0" function="internal">
        <lane id=":J31_0_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="294.75,111.00 294.39,108.48 293.31,106.69 291.52,105.61 289.00,105.25"/>
        <lane id=":J31_0_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="294.75,111.00 294.39,106.95 293.31,104.06 291.52,102.33 289.00,101.75"/>
    </edge>
    <edge id=":J31_2" function="internal">
        <lane id=":J31_2_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="294.75,111.00 294.75,89.00"/>
        <lane id=":J31_2_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="294.75,111.00 295.30,104.75 296.50,100.00 297.70,95.25 298.25,89.00"/>
        <lane id=":J31_2_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="298.25,111.00 298.25,89.00"/>
    </edge>
    <edge id=":J31_5" function="internal">
        <lane id=":J31_5_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="298.25,111.00 299.35,105.56 300.00,104.36"/>
        <lane id=":J31_5_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="298.25,111.00 299.05,105.42"/>
    </edge>
    <edge id=":J31_7" function="internal">
        <lane id=":J31_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="298.25,111.00 299.12,109.69"/>
    </edge>
    <edge id=":J31_32" function="internal">
        <lane id=":J31_32_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="300.00,104.36 302.23,100.29 306.32,96.32 311.00,94.75"/>
    </edge>
    <edge id=":J31_33" function="internal">
        <lane id=":J31_33_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="299.05,105.42 301.44,101.44 305.42,99.05 311.00,98.25"/>
    </edge>
    <edge id=":J31_34" function="internal">
        <lane id=":J31_34_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="299.12,109.69 300.00,109.25 300.88,109.69 301.75,111.00"/>
    </edge>
    <edge id=":J31_8" function="internal">
        <lane id=":J31_8_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="311.00,105.25 308.48,105.61 306.69,106.69 305.61,108.48 305.25,111.00"/>
        <lane id=":J31_8_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="311.00,105.25 306.95,105.61 304.06,106.69 302.33,108.48 301.75,111.00"/>
    </edge>
    <edge id=":J31_10" function="internal">
        <lane id=":J31_10_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="311.00,105.25 289.00,105.25"/>
        <lane id=":J31_10_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="311.00,105.25 304.75,104.70 300.00,103.50 295.25,102.30 289.00,101.75"/>
        <lane id=":J31_10_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="311.00,101.75 289.00,101.75"/>
    </edge>
    <edge id=":J31_13" function="internal">
        <lane id=":J31_13_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="311.00,101.75 305.56,100.65 300.29,97.77 296.32,93.68 294.75,89.00"/>
        <lane id=":J31_13_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="311.00,101.75 305.42,100.95 301.44,98.56 299.05,94.58 298.25,89.00"/>
    </edge>
    <edge id=":J31_15" function="internal">
        <lane id=":J31_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="311.00,101.75 309.69,100.88 309.25,100.00 309.69,99.12 311.00,98.25"/>
    </edge>
    <edge id=":J31_16" function="internal">
        <lane id=":J31_16_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="305.25,89.00 305.61,91.52 306.69,93.31 308.48,94.39 311.00,94.75"/>
        <lane id=":J31_16_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="305.25,89.00 305.61,93.05 306.69,95.94 308.48,97.67 311.00,98.25"/>
    </edge>
    <edge id=":J31_18" function="internal">
        <lane id=":J31_18_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="305.25,89.00 305.25,111.00"/>
        <lane id=":J31_18_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="305.25,89.00 304.70,95.25 303.50,100.00 302.30,104.75 301.75,111.00"/>
        <lane id=":J31_18_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="301.75,89.00 301.75,111.00"/>
    </edge>
    <edge id=":J31_21" function="internal">
        <lane id=":J31_21_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="301.75,89.00 300.65,94.44 300.00,95.64"/>
        <lane id=":J31_21_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="301.75,89.00 300.95,94.58"/>
    </edge>
    <edge id=":J31_23" function="internal">
        <lane id=":J31_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="301.75,89.00 300.88,90.31"/>
    </edge>
    <edge id=":J31_35" function="internal">
        <lane id=":J31_35_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="300.00,95.64 297.77,99.71 293.68,103.68 289.00,105.25"/>
    </edge>
    <edge id=":J31_36" function="internal">
        <lane id=":J31_36_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="300.95,94.58 298.56,98.56 294.58,100.95 289.00,101.75"/>
    </edge>
    <edge id=":J31_37" function="internal">
        <lane id=":J31_37_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="300.88,90.31 300.00,90.75 299.12,90.31 298.25,89.00"/>
    </edge>
    <edge id=":J31_24" function="internal">
        <lane id=":J31_24_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="289.00,94.75 291.52,94.39 293.31,93.31 294.39,91.52 294.75,89.00"/>
        <lane id=":J31_24_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="289.00,94.75 293.05,94.39 295.94,93.31 297.67,91.52 298.25,89.00"/>
    </edge>
    <edge id=":J31_26" function="internal">
        <lane id=":J31_26_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="289.00,94.75 311.00,94.75"/>
        <lane id=":J31_26_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="289.00,94.75 295.25,95.30 300.00,96.50 304.75,97.70 311.00,98.25"/>
        <lane id=":J31_26_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="289.00,98.25 311.00,98.25"/>
    </edge>
    <edge id=":J31_29" function="internal">
        <lane id=":J31_29_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="289.00,98.25 294.44,99.35 299.71,102.23 303.68,106.32 305.25,111.00"/>
        <lane id=":J31_29_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="289.00,98.25 294.58,99.05 298.56,101.44 300.95,105.42 301.75,111.00"/>
    </edge>
    <edge id=":J31_31" function="internal">
        <lane id=":J31_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="289.00,98.25 290.31,99.12 290.75,100.00 290.31,100.88 289.00,101.75"/>
    </edge>
    <edge id=":J32_0" function="internal">
        <lane id=":J32_0_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="294.75,211.00 294.39,208.48 293.31,206.69 291.52,205.61 289.00,205.25"/>
        <lane id=":J32_0_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="294.75,211.00 294.39,206.95 293.31,204.06 291.52,202.33 289.00,201.75"/>
    </edge>
    <edge id=":J32_2" function="internal">
        <lane id=":J32_2_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="294.75,211.00 294.75,189.00"/>
        <lane id=":J32_2_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="294.75,211.00 295.30,204.75 296.50,200.00 297.70,195.25 298.25,189.00"/>
        <lane id=":J32_2_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="298.25,211.00 298.25,189.00"/>
    </edge>
    <edge id=":J32_5" function="internal">
        <lane id=":J32_5_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="298.25,211.00 299.35,205.56 300.00,204.36"/>
        <lane id=":J32_5_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="298.25,211.00 299.05,205.42"/>
    </edge>
    <edge id=":J32_7" function="internal">
        <lane id=":J32_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="298.25,211.00 299.12,209.69"/>
    </edge>
    <edge id=":J32_32" function="internal">
        <lane id=":J32_32_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="300.00,204.36 302.23,200.29 306.32,196.32 311.00,194.75"/>
    </edge>
    <edge id=":J32_33" function="internal">
        <lane id=":J32_33_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="299.05,205.42 301.44,201.44 305.42,199.05 311.00,198.25"/>
    </edge>
    <edge id=":J32_34" function="internal">
        <lane id=":J32_34_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="299.12,209.69 300.00,209.25 300.88,209.69 301.75,211.00"/>
    </edge>
    <edge id=":J32_8" function="internal">
        <lane id=":J32_8_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="311.00,205.25 308.48,205.61 306.69,206.69 305.61,208.48 305.25,211.00"/>
        <lane id=":J32_8_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="311.00,205.25 306.95,205.61 304.06,206.69 302.33,208.48 301.75,211.00"/>
    </edge>
    <edge id=":J32_10" function="internal">
        <lane id=":J32_10_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="311.00,205.25 289.00,205.25"/>
        <lane id=":J32_10_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="311.00,205.25 304.75,204.70 300.00,203.50 295.25,202.30 289.00,201.75"/>
        <lane id=":J32_10_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="311.00,201.75 289.00,201.75"/>
    </edge>
    <edge id=":J32_13" function="internal">
        <lane id=":J32_13_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="311.00,201.75 305.56,200.65 300.29,197.77 296.32,193.68 294.75,189.00"/>
        <lane id=":J32_13_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="311.00,201.75 305.42,200.95 301.44,198.56 299.05,194.58 298.25,189.00"/>
    </edge>
    <edge id=":J32_15" function="internal">
        <lane id=":J32_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="311.00,201.75 309.69,200.88 309.25,200.00 309.69,199.12 311.00,198.25"/>
    </edge>
    <edge id=":J32_16" function="internal">
        <lane id=":J32_16_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="305.25,189.00 305.61,191.52 306.69,193.31 308.48,194.39 311.00,194.75"/>
        <lane id=":J32_16_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="305.25,189.00 305.61,193.05 306.69,195.94 308.48,197.67 311.00,198.25"/>
    </edge>
    <edge id=":J32_18" function="internal">
        <lane id=":J32_18_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="305.25,189.00 305.25,211.00"/>
        <lane id=":J32_18_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="305.25,189.00 304.70,195.25 303.50,200.00 302.30,204.75 301.75,211.00"/>
        <lane id=":J32_18_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="301.75,189.00 301.75,211.00"/>
    </edge>
    <edge id=":J32_21" function="internal">
        <lane id=":J32_21_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="301.75,189.00 300.65,194.44 300.00,195.64"/>
        <lane id=":J32_21_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="301.75,189.00 300.95,194.58"/>
    </edge>
    <edge id=":J32_23" function="internal">
        <lane id=":J32_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="301.75,189.00 300.88,190.31"/>
    </edge>
    <edge id=":J32_35" function="internal">
        <lane id=":J32_35_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="300.00,195.64 297.77,199.71 293.68,203.68 289.00,205.25"/>
    </edge>
    <edge id=":J32_36" function="internal">
        <lane id=":J32_36_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="300.95,194.58 298.56,198.56 294.58,200.95 289.00,201.75"/>
    </edge>
    <edge id=":J32_37" function="internal">
        <lane id=":J32_37_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="300.88,190.31 300.00,190.75 299.12,190.31 298.25,189.00"/>
    </edge>
    <edge id=":J32_24" function="internal">
        <lane id=":J32_24_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="289.00,194.75 291.52,194.39 293.31,193.31 294.39,191.52 294.75,189.00"/>
        <lane id=":J32_24_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="289.00,194.75 293.05,194.39 295.94,193.31 297.67,191.52 298.25,189.00"/>
    </edge>
    <edge id=":J32_26" function="internal">
        <lane id=":J32_26_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="289.00,194.75 311.00,194.75"/>
        <lane id=":J32_26_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="289.00,194.75 295.25,195.30 300.00,196.50 304.75,197.70 311.00,198.25"/>
        <lane id=":J32_26_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="289.00,198.25 311.00,198.25"/>
    </edge>
    <edge id=":J32_29" function="internal">
        <lane id=":J32_29_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="289.00,198.25 294.44,199.35 299.71,202.23 303.68,206.32 305.25,211.00"/>
        <lane id=":J32_29_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="289.00,198.25 294.58,199.05 298.56,201.44 300.95,205.42 301.75,211.00"/>
    </edge>
    <edge id=":J32_31" function="internal">
        <lane id=":J32_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="289.00,198.25 290.31,199.12 290.75,200.00 290.31,200.88 289.00,201.75"/>
    </edge>
    <edge id=":J33_0" function="internal">
        <lane id=":J33_0_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="294.75,311.00 294.39,308.48 293.31,306.69 291.52,305.61 289.00,305.25"/>
        <lane id=":J33_0_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="294.75,311.00 294.39,306.95 293.31,304.06 291.52,302.33 289.00,301.75"/>
    </edge>
    <edge id=":J33_2" function="internal">
        <lane id=":J33_2_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="294.75,311.00 294.75,289.00"/>
        <lane id=":J33_2_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="294.75,311.00 295.30,304.75 296.50,300.00 297.70,295.25 298.25,289.00"/>
        <lane id=":J33_2_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="298.25,311.00 298.25,289.00"/>
    </edge>
    <edge id=":J33_5" function="internal">
        <lane id=":J33_5_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="298.25,311.00 299.35,305.56 300.00,304.36"/>
        <lane id=":J33_5_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="298.25,311.00 299.05,305.42"/>
    </edge>
    <edge id=":J33_7" function="internal">
        <lane id=":J33_7_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="298.25,311.00 299.12,309.69"/>
    </edge>
    <edge id=":J33_32" function="internal">
        <lane id=":J33_32_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="300.00,304.36 302.23,300.29 306.32,296.32 311.00,294.75"/>
    </edge>
    <edge id=":J33_33" function="internal">
        <lane id=":J33_33_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="299.05,305.42 301.44,301.44 305.42,299.05 311.00,298.25"/>
    </edge>
    <edge id=":J33_34" function="internal">
        <lane id=":J33_34_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="299.12,309.69 300.00,309.25 300.88,309.69 301.75,311.00"/>
    </edge>
    <edge id=":J33_8" function="internal">
        <lane id=":J33_8_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="311.00,305.25 308.48,305.61 306.69,306.69 305.61,308.48 305.25,311.00"/>
        <lane id=":J33_8_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="311.00,305.25 306.95,305.61 304.06,306.69 302.33,308.48 301.75,311.00"/>
    </edge>
    <edge id=":J33_10" function="internal">
        <lane id=":J33_10_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="311.00,305.25 289.00,305.25"/>
        <lane id=":J33_10_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="311.00,305.25 304.75,304.70 300.00,303.50 295.25,302.30 289.00,301.75"/>
        <lane id=":J33_10_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="311.00,301.75 289.00,301.75"/>
    </edge>
    <edge id=":J33_13" function="internal">
        <lane id=":J33_13_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="311.00,301.75 305.56,300.65 300.29,297.77 296.32,293.68 294.75,289.00"/>
        <lane id=":J33_13_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="311.00,301.75 305.42,300.95 301.44,298.56 299.05,294.58 298.25,289.00"/>
    </edge>
    <edge id=":J33_15" function="internal">
        <lane id=":J33_15_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="311.00,301.75 309.69,300.88 309.25,300.00 309.69,299.12 311.00,298.25"/>
    </edge>
    <edge id=":J33_16" function="internal">
        <lane id=":J33_16_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="305.25,289.00 305.61,291.52 306.69,293.31 308.48,294.39 311.00,294.75"/>
        <lane id=":J33_16_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="305.25,289.00 305.61,293.05 306.69,295.94 308.48,297.67 311.00,298.25"/>
    </edge>
    <edge id=":J33_18" function="internal">
        <lane id=":J33_18_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="305.25,289.00 305.25,311.00"/>
        <lane id=":J33_18_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="305.25,289.00 304.70,295.25 303.50,300.00 302.30,304.75 301.75,311.00"/>
        <lane id=":J33_18_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="301.75,289.00 301.75,311.00"/>
    </edge>
    <edge id=":J33_21" function="internal">
        <lane id=":J33_21_0" index="0" allow="passenger" speed="9.90" length="6.91" width="3.50" shape="301.75,289.00 300.65,294.44 300.00,295.64"/>
        <lane id=":J33_21_1" index="1" allow="passenger" speed="9.55" length="5.63" width="3.50" shape="301.75,289.00 300.95,294.58"/>
    </edge>
    <edge id=":J33_23" function="internal">
        <lane id=":J33_23_0" index="0" allow="passenger" speed="3.82" length="1.58" width="3.50" shape="301.75,289.00 300.88,290.31"/>
    </edge>
    <edge id=":J33_35" function="internal">
        <lane id=":J33_35_0" index="0" allow="passenger" speed="9.90" length="15.28" width="3.50" shape="300.00,295.64 297.77,299.71 293.68,303.68 289.00,305.25"/>
    </edge>
    <edge id=":J33_36" function="internal">
        <lane id=":J33_36_0" index="0" allow="passenger" speed="9.55" length="14.93" width="3.50" shape="300.95,294.58 298.56,298.56 294.58,300.95 289.00,301.75"/>
    </edge>
    <edge id=":J33_37" function="internal">
        <lane id=":J33_37_0" index="0" allow="passenger" speed="3.82" length="3.53" width="3.50" shape="300.88,290.31 300.00,290.75 299.12,290.31 298.25,289.00"/>
    </edge>
    <edge id=":J33_24" function="internal">
        <lane id=":J33_24_0" index="0" allow="passenger" speed="6.62" length="9.27" width="3.50" shape="289.00,294.75 291.52,294.39 293.31,293.31 294.39,291.52 294.75,289.00"/>
        <lane id=":J33_24_1" index="1" allow="passenger" speed="7.50" length="12.23" width="3.50" shape="289.00,294.75 293.05,294.39 295.94,293.31 297.67,291.52 298.25,289.00"/>
    </edge>
    <edge id=":J33_26" function="internal">
        <lane id=":J33_26_0" index="0" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="289.00,294.75 311.00,294.75"/>
        <lane id=":J33_26_1" index="1" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="289.00,294.75 295.25,295.30 300.00,296.50 304.75,297.70 311.00,298.25"/>
        <lane id=":J33_26_2" index="2" allow="passenger" speed="22.22" length="22.12" width="3.50" shape="289.00,298.25 311.00,298.25"/>
    </edge>
    <edge id=":J33_29" function="internal">
        <lane id=":J33_29_0" index="0" allow="passenger" speed="9.90" length="22.19" width="3.50" shape="289.00,298.25 294.44,299.35 299.71,302.23 303.68,306.32 305.25,311.00"/>
        <lane id=":J33_29_1" index="1" allow="passenger" speed="9.55" length="20.56" width="3.50" shape="289.00,298.25 294.58,299.05 298.56,301.44 300.95,305.42 301.75,311.00"/>
    </edge>
    <edge id=":J33_31" function="internal">
        <lane id=":J33_31_0" index="0" allow="passenger" speed="3.82" length="5.11" width="3.50" shape="289.00,298.25 290.31,299.12 290.75,300.00 290.31,300.88 289.00,301.75"/>
    </edge>

    <edge id="J00_J01" from="J00" to="J01" priority="-1">
        <lane id="J00_J01_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="5.25,11.00 5.25,89.00"/>
        <lane id="J00_J01_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="1.75,11.00 1.75,89.00"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="-1">
        <lane id="J00_J10_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="11.00,-5.25 89.00,-5.25"/>
        <lane id="J00_J10_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="11.00,-1.75 89.00,-1.75"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="-1">
        <lane id="J01_J00_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="-5.25,89.00 -5.25,11.00"/>
        <lane id="J01_J00_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="-1.75,89.00 -1.75,11.00"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="-1">
        <lane id="J01_J02_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="5.25,111.00 5.25,189.00"/>
        <lane id="J01_J02_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="1.75,111.00 1.75,189.00"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="-1">
        <lane id="J01_J11_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="11.00,94.75 89.00,94.75"/>
        <lane id="J01_J11_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="11.00,98.25 89.00,98.25"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="-1">
        <lane id="J02_J01_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="-5.25,189.00 -5.25,111.00"/>
        <lane id="J02_J01_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="-1.75,189.00 -1.75,111.00"/>
    </edge>
    <edge id="J02_J03" from="J02" to="J03" priority="-1">
        <lane id="J02_J03_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="5.25,211.00 5.25,289.00"/>
        <lane id="J02_J03_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="1.75,211.00 1.75,289.00"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="-1">
        <lane id="J02_J12_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="11.00,194.75 89.00,194.75"/>
        <lane id="J02_J12_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="11.00,198.25 89.00,198.25"/>
    </edge>
    <edge id="J03_J02" from="J03" to="J02" priority="-1">
        <lane id="J03_J02_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="-5.25,289.00 -5.25,211.00"/>
        <lane id="J03_J02_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="-1.75,289.00 -1.75,211.00"/>
    </edge>
    <edge id="J03_J13" from="J03" to="J13" priority="-1">
        <lane id="J03_J13_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="11.00,294.75 89.00,294.75"/>
        <lane id="J03_J13_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="11.00,298.25 89.00,298.25"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="-1">
        <lane id="J10_J00_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="89.00,5.25 11.00,5.25"/>
        <lane id="J10_J00_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="89.00,1.75 11.00,1.75"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="-1">
        <lane id="J10_J11_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="105.25,11.00 105.25,89.00"/>
        <lane id="J10_J11_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="101.75,11.00 101.75,89.00"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="-1">
        <lane id="J10_J20_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="111.00,-5.25 189.00,-5.25"/>
        <lane id="J10_J20_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="111.00,-1.75 189.00,-1.75"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="-1">
        <lane id="J11_J01_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="89.00,105.25 11.00,105.25"/>
        <lane id="J11_J01_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="89.00,101.75 11.00,101.75"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="-1">
        <lane id="J11_J10_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="94.75,89.00 94.75,11.00"/>
        <lane id="J11_J10_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="98.25,89.00 98.25,11.00"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="-1">
        <lane id="J11_J12_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="105.25,111.00 105.25,189.00"/>
        <lane id="J11_J12_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="101.75,111.00 101.75,189.00"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="-1">
        <lane id="J11_J21_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="111.00,94.75 189.00,94.75"/>
        <lane id="J11_J21_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="111.00,98.25 189.00,98.25"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="-1">
        <lane id="J12_J02_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="89.00,205.25 11.00,205.25"/>
        <lane id="J12_J02_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="89.00,201.75 11.00,201.75"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="-1">
        <lane id="J12_J11_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="94.75,189.00 94.75,111.00"/>
        <lane id="J12_J11_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="98.25,189.00 98.25,111.00"/>
    </edge>
    <edge id="J12_J13" from="J12" to="J13" priority="-1">
        <lane id="J12_J13_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="105.25,211.00 105.25,289.00"/>
        <lane id="J12_J13_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="101.75,211.00 101.75,289.00"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="-1">
        <lane id="J12_J22_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="111.00,194.75 189.00,194.75"/>
        <lane id="J12_J22_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="111.00,198.25 189.00,198.25"/>
    </edge>
    <edge id="J13_J03" from="J13" to="J03" priority="-1">
        <lane id="J13_J03_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="89.00,305.25 11.00,305.25"/>
        <lane id="J13_J03_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="89.00,301.75 11.00,301.75"/>
    </edge>
    <edge id="J13_J12" from="J13" to="J12" priority="-1">
        <lane id="J13_J12_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="94.75,289.00 94.75,211.00"/>
        <lane id="J13_J12_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="98.25,289.00 98.25,211.00"/>
    </edge>
    <edge id="J13_J23" from="J13" to="J23" priority="-1">
        <lane id="J13_J23_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="111.00,294.75 189.00,294.75"/>
        <lane id="J13_J23_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="111.00,298.25 189.00,298.25"/>
    </edge>
    <edge id="J20_J10" from="J20" to="J10" priority="-1">
        <lane id="J20_J10_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="189.00,5.25 111.00,5.25"/>
        <lane id="J20_J10_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="189.00,1.75 111.00,1.75"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="-1">
        <lane id="J20_J21_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="205.25,11.00 205.25,89.00"/>
        <lane id="J20_J21_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="201.75,11.00 201.75,89.00"/>
    </edge>
    <edge id="J20_J30" from="J20" to="J30" priority="-1">
        <lane id="J20_J30_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="211.00,-5.25 289.00,-5.25"/>
        <lane id="J20_J30_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="211.00,-1.75 289.00,-1.75"/>
    </edge>
    <edge id="J21_J11" from="J21" to="J11" priority="-1">
        <lane id="J21_J11_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="189.00,105.25 111.00,105.25"/>
        <lane id="J21_J11_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="189.00,101.75 111.00,101.75"/>
    </edge>
    <edge id="J21_J20" from="J21" to="J20" priority="-1">
        <lane id="J21_J20_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="194.75,89.00 194.75,11.00"/>
        <lane id="J21_J20_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="198.25,89.00 198.25,11.00"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="-1">
        <lane id="J21_J22_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="205.25,111.00 205.25,189.00"/>
        <lane id="J21_J22_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="201.75,111.00 201.75,189.00"/>
    </edge>
    <edge id="J21_J31" from="J21" to="J31" priority="-1">
        <lane id="J21_J31_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="211.00,94.75 289.00,94.75"/>
        <lane id="J21_J31_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="211.00,98.25 289.00,98.25"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="-1">
        <lane id="J22_J12_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="189.00,205.25 111.00,205.25"/>
        <lane id="J22_J12_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="189.00,201.75 111.00,201.75"/>
    </edge>
    <edge id="J22_J21" from="J22" to="J21" priority="-1">
        <lane id="J22_J21_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="194.75,189.00 194.75,111.00"/>
        <lane id="J22_J21_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="198.25,189.00 198.25,111.00"/>
    </edge>
    <edge id="J22_J23" from="J22" to="J23" priority="-1">
        <lane id="J22_J23_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="205.25,211.00 205.25,289.00"/>
        <lane id="J22_J23_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="201.75,211.00 201.75,289.00"/>
    </edge>
    <edge id="J22_J32" from="J22" to="J32" priority="-1">
        <lane id="J22_J32_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="211.00,194.75 289.00,194.75"/>
        <lane id="J22_J32_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="211.00,198.25 289.00,198.25"/>
    </edge>
    <edge id="J23_J13" from="J23" to="J13" priority="-1">
        <lane id="J23_J13_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="189.00,305.25 111.00,305.25"/>
        <lane id="J23_J13_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="189.00,301.75 111.00,301.75"/>
    </edge>
    <edge id="J23_J22" from="J23" to="J22" priority="-1">
        <lane id="J23_J22_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="194.75,289.00 194.75,211.00"/>
        <lane id="J23_J22_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="198.25,289.00 198.25,211.00"/>
    </edge>
    <edge id="J23_J33" from="J23" to="J33" priority="-1">
        <lane id="J23_J33_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="211.00,294.75 289.00,294.75"/>
        <lane id="J23_J33_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="211.00,298.25 289.00,298.25"/>
    </edge>
    <edge id="J30_J20" from="J30" to="J20" priority="-1">
        <lane id="J30_J20_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="289.00,5.25 211.00,5.25"/>
        <lane id="J30_J20_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="289.00,1.75 211.00,1.75"/>
    </edge>
    <edge id="J30_J31" from="J30" to="J31" priority="-1">
        <lane id="J30_J31_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="305.25,11.00 305.25,89.00"/>
        <lane id="J30_J31_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="301.75,11.00 301.75,89.00"/>
    </edge>
    <edge id="J31_J21" from="J31" to="J21" priority="-1">
        <lane id="J31_J21_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="289.00,105.25 211.00,105.25"/>
        <lane id="J31_J21_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="289.00,101.75 211.00,101.75"/>
    </edge>
    <edge id="J31_J30" from="J31" to="J30" priority="-1">
        <lane id="J31_J30_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="294.75,89.00 294.75,11.00"/>
        <lane id="J31_J30_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="298.25,89.00 298.25,11.00"/>
    </edge>
    <edge id="J31_J32" from="J31" to="J32" priority="-1">
        <lane id="J31_J32_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="305.25,111.00 305.25,189.00"/>
        <lane id="J31_J32_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="301.75,111.00 301.75,189.00"/>
    </edge>
    <edge id="J32_J22" from="J32" to="J22" priority="-1">
        <lane id="J32_J22_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="289.00,205.25 211.00,205.25"/>
        <lane id="J32_J22_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="289.00,201.75 211.00,201.75"/>
    </edge>
    <edge id="J32_J31" from="J32" to="J31" priority="-1">
        <lane id="J32_J31_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="294.75,189.00 294.75,111.00"/>
        <lane id="J32_J31_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="298.25,189.00 298.25,111.00"/>
    </edge>
    <edge id="J32_J33" from="J32" to="J33" priority="-1">
        <lane id="J32_J33_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="305.25,211.00 305.25,289.00"/>
        <lane id="J32_J33_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="301.75,211.00 301.75,289.00"/>
    </edge>
    <edge id="J33_J23" from="J33" to="J23" priority="-1">
        <lane id="J33_J23_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="289.00,305.25 211.00,305.25"/>
        <lane id="J33_J23_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="289.00,301.75 211.00,301.75"/>
    </edge>
    <edge id="J33_J32" from="J33" to="J32" priority="-1">
        <lane id="J33_J32_0" index="0" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="294.75,289.00 294.75,211.00"/>
        <lane id="J33_J32_1" index="1" allow="passenger" speed="22.22" length="78.00" width="3.50" shape="298.25,289.00 298.25,211.00"/>
    </edge>
    <edge id="in_e0" from="E0" to="J30" priority="-1">
        <lane id="in_e0_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="371.00,5.25 311.00,5.25"/>
        <lane id="in_e0_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="371.00,1.75 311.00,1.75"/>
    </edge>
    <edge id="in_e1" from="E1" to="J31" priority="-1">
        <lane id="in_e1_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="371.00,105.25 311.00,105.25"/>
        <lane id="in_e1_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="371.00,101.75 311.00,101.75"/>
    </edge>
    <edge id="in_e2" from="E2" to="J32" priority="-1">
        <lane id="in_e2_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="371.00,205.25 311.00,205.25"/>
        <lane id="in_e2_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="371.00,201.75 311.00,201.75"/>
    </edge>
    <edge id="in_e3" from="E3" to="J33" priority="-1">
        <lane id="in_e3_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="371.00,305.25 311.00,305.25"/>
        <lane id="in_e3_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="371.00,301.75 311.00,301.75"/>
    </edge>
    <edge id="in_n0" from="N0" to="J03" priority="-1">
        <lane id="in_n0_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-5.25,371.00 -5.25,311.00"/>
        <lane id="in_n0_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-1.75,371.00 -1.75,311.00"/>
    </edge>
    <edge id="in_n1" from="N1" to="J13" priority="-1">
        <lane id="in_n1_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="94.75,371.00 94.75,311.00"/>
        <lane id="in_n1_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="98.25,371.00 98.25,311.00"/>
    </edge>
    <edge id="in_n2" from="N2" to="J23" priority="-1">
        <lane id="in_n2_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="194.75,371.00 194.75,311.00"/>
        <lane id="in_n2_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="198.25,371.00 198.25,311.00"/>
    </edge>
    <edge id="in_n3" from="N3" to="J33" priority="-1">
        <lane id="in_n3_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="294.75,371.00 294.75,311.00"/>
        <lane id="in_n3_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="298.25,371.00 298.25,311.00"/>
    </edge>
    <edge id="in_s0" from="S0" to="J00" priority="-1">
        <lane id="in_s0_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="5.25,-71.00 5.25,-11.00"/>
        <lane id="in_s0_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="1.75,-71.00 1.75,-11.00"/>
    </edge>
    <edge id="in_s1" from="S1" to="J10" priority="-1">
        <lane id="in_s1_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="105.25,-71.00 105.25,-11.00"/>
        <lane id="in_s1_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="101.75,-71.00 101.75,-11.00"/>
    </edge>
    <edge id="in_s2" from="S2" to="J20" priority="-1">
        <lane id="in_s2_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="205.25,-71.00 205.25,-11.00"/>
        <lane id="in_s2_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="201.75,-71.00 201.75,-11.00"/>
    </edge>
    <edge id="in_s3" from="S3" to="J30" priority="-1">
        <lane id="in_s3_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="305.25,-71.00 305.25,-11.00"/>
        <lane id="in_s3_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="301.75,-71.00 301.75,-11.00"/>
    </edge>
    <edge id="in_w0" from="W0" to="J00" priority="-1">
        <lane id="in_w0_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-71.00,-5.25 -11.00,-5.25"/>
        <lane id="in_w0_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-71.00,-1.75 -11.00,-1.75"/>
    </edge>
    <edge id="in_w1" from="W1" to="J01" priority="-1">
        <lane id="in_w1_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-71.00,94.75 -11.00,94.75"/>
        <lane id="in_w1_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-71.00,98.25 -11.00,98.25"/>
    </edge>
    <edge id="in_w2" from="W2" to="J02" priority="-1">
        <lane id="in_w2_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-71.00,194.75 -11.00,194.75"/>
        <lane id="in_w2_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-71.00,198.25 -11.00,198.25"/>
    </edge>
    <edge id="in_w3" from="W3" to="J03" priority="-1">
        <lane id="in_w3_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-71.00,294.75 -11.00,294.75"/>
        <lane id="in_w3_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-71.00,298.25 -11.00,298.25"/>
    </edge>
    <edge id="out_e0" from="J30" to="E0" priority="-1">
        <lane id="out_e0_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="311.00,-5.25 371.00,-5.25"/>
        <lane id="out_e0_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="311.00,-1.75 371.00,-1.75"/>
    </edge>
    <edge id="out_e1" from="J31" to="E1" priority="-1">
        <lane id="out_e1_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="311.00,94.75 371.00,94.75"/>
        <lane id="out_e1_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="311.00,98.25 371.00,98.25"/>
    </edge>
    <edge id="out_e2" from="J32" to="E2" priority="-1">
        <lane id="out_e2_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="311.00,194.75 371.00,194.75"/>
        <lane id="out_e2_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="311.00,198.25 371.00,198.25"/>
    </edge>
    <edge id="out_e3" from="J33" to="E3" priority="-1">
        <lane id="out_e3_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="311.00,294.75 371.00,294.75"/>
        <lane id="out_e3_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="311.00,298.25 371.00,298.25"/>
    </edge>
    <edge id="out_n0" from="J03" to="N0" priority="-1">
        <lane id="out_n0_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="5.25,311.00 5.25,371.00"/>
        <lane id="out_n0_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="1.75,311.00 1.75,371.00"/>
    </edge>
    <edge id="out_n1" from="J13" to="N1" priority="-1">
        <lane id="out_n1_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="105.25,311.00 105.25,371.00"/>
        <lane id="out_n1_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="101.75,311.00 101.75,371.00"/>
    </edge>
    <edge id="out_n2" from="J23" to="N2" priority="-1">
        <lane id="out_n2_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="205.25,311.00 205.25,371.00"/>
        <lane id="out_n2_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="201.75,311.00 201.75,371.00"/>
    </edge>
    <edge id="out_n3" from="J33" to="N3" priority="-1">
        <lane id="out_n3_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="305.25,311.00 305.25,371.00"/>
        <lane id="out_n3_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="301.75,311.00 301.75,371.00"/>
    </edge>
    <edge id="out_s0" from="J00" to="S0" priority="-1">
        <lane id="out_s0_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-5.25,-11.00 -5.25,-71.00"/>
        <lane id="out_s0_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-1.75,-11.00 -1.75,-71.00"/>
    </edge>
    <edge id="out_s1" from="J10" to="S1" priority="-1">
        <lane id="out_s1_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="94.75,-11.00 94.75,-71.00"/>
        <lane id="out_s1_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="98.25,-11.00 98.25,-71.00"/>
    </edge>
    <edge id="out_s2" from="J20" to="S2" priority="-1">
        <lane id="out_s2_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="194.75,-11.00 194.75,-71.00"/>
        <lane id="out_s2_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="198.25,-11.00 198.25,-71.00"/>
    </edge>
    <edge id="out_s3" from="J30" to="S3" priority="-1">
        <lane id="out_s3_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="294.75,-11.00 294.75,-71.00"/>
        <lane id="out_s3_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="298.25,-11.00 298.25,-71.00"/>
    </edge>
    <edge id="out_w0" from="J00" to="W0" priority="-1">
        <lane id="out_w0_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-11.00,5.25 -71.00,5.25"/>
        <lane id="out_w0_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-11.00,1.75 -71.00,1.75"/>
    </edge>
    <edge id="out_w1" from="J01" to="W1" priority="-1">
        <lane id="out_w1_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-11.00,105.25 -71.00,105.25"/>
        <lane id="out_w1_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-11.00,101.75 -71.00,101.75"/>
    </edge>
    <edge id="out_w2" from="J02" to="W2" priority="-1">
        <lane id="out_w2_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-11.00,205.25 -71.00,205.25"/>
        <lane id="out_w2_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-11.00,201.75 -71.00,201.75"/>
    </edge>
    <edge id="out_w3" from="J03" to="W3" priority="-1">
        <lane id="out_w3_0" index="0" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-11.00,305.25 -71.00,305.25"/>
        <lane id="out_w3_1" index="1" allow="passenger" speed="22.22" length="60.00" width="3.50" shape="-11.00,301.75 -71.00,301.75"/>
    </edge>

    <junction id="E0" type="dead_end" x="371.00" y="0.00" incLanes="out_e0_0 out_e0_1" intLanes="" shape="371.00,0.00 371.00,-7.00 371.00,0.00" fringe="outer"/>
    <junction id="E1" type="dead_end" x="371.00" y="100.00" incLanes="out_e1_0 out_e1_1" intLanes="" shape="371.00,100.00 371.00,93.00 371.00,100.00" fringe="outer"/>
    <junction id="E2" type="dead_end" x="371.00" y="200.00" incLanes="out_e2_0 out_e2_1" intLanes="" shape="371.00,200.00 371.00,193.00 371.00,200.00" fringe="outer"/>
    <junction id="E3" type="dead_end" x="371.00" y="300.00" incLanes="out_e3_0 out_e3_1" intLanes="" shape="371.00,300.00 371.00,293.00 371.00,300.00" fringe="outer"/>
    <junction id="J00" type="priority" x="0.00" y="0.00" incLanes="J01_J00_0 J01_J00_1 J10_J00_0 J10_J00_1 in_s0_0 in_s0_1 in_w0_0 in_w0_1" intLanes=":J00_0_0 :J00_0_1 :J00_2_0 :J00_2_1 :J00_2_2 :J00_32_0 :J00_33_0 :J00_34_0 :J00_8_0 :J00_8_1 :J00_10_0 :J00_10_1 :J00_10_2 :J00_13_0 :J00_13_1 :J00_15_0 :J00_16_0 :J00_16_1 :J00_18_0 :J00_18_1 :J00_18_2 :J00_35_0 :J00_36_0 :J00_37_0 :J00_24_0 :J00_24_1 :J00_26_0 :J00_26_1 :J00_26_2 :J00_29_0 :J00_29_1 :J00_31_0" shape="-7.00,11.00 7.00,11.00 7.44,8.78 8.00,8.00 8.78,7.44 9.78,7.11 11.00,7.00 11.00,-7.00 8.78,-7.44 8.00,-8.00 7.44,-8.78 7.11,-9.78 7.00,-11.00 -7.00,-11.00 -7.44,-8.78 -8.00,-8.00 -8.78,-7.44 -9.78,-7.11 -11.00,-7.00 -11.00,7.00 -8.78,7.44 -8.00,8.00 -7.44,8.78 -7.11,9.78">
        <request index="0"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000000" foes="01111111111000000111110000000000" cont="0"/>
        <request index="3"  response="00000000000000000000000000010000" foes="01111111111000000111110000010000" cont="0"/>
        <request index="4"  response="00000000000000000000000000000000" foes="01111111111000000111110000001000" cont="0"/>
        <request index="5"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="6"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="7"  response="01100000000111000000001100000000" foes="01100000000111000000001100000000" cont="1"/>
        <request index="8"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="9"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="10" response="00000000011111000000000001111111" foes="11100000011111000000000001111111" cont="0"/>
        <request index="11" response="00000000011111000001000001111111" foes="11100000011111000001000001111111" cont="0"/>
        <request index="12" response="00000000011111000000000001111111" foes="11100000011111000000100001111111" cont="0"/>
        <request index="13" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="14" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="15" response="00011100000000110000000001100000" foes="00011100000000110000000001100000" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="18" response="00000000000000000000000000000000" foes="01111100000000000111111111100000" cont="0"/>
        <request index="19" response="00000000000100000000000000000000" foes="01111100000100000111111111100000" cont="0"/>
        <request index="20" response="00000000000000000000000000000000" foes="01111100000010000111111111100000" cont="0"/>
        <request index="21" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="22" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="23" response="00000011000000000110000000011100" foes="00000011000000000110000000011100" cont="1"/>
        <request index="24" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="25" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="26" response="00000000011111110000000001111100" foes="00000000011111111110000001111100" cont="0"/>
        <request index="27" response="00010000011111110000000001111100" foes="00010000011111111110000001111100" cont="0"/>
        <request index="28" response="00000000011111110000000001111100" foes="00001000011111111110000001111100" cont="0"/>
        <request index="29" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="30" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="31" response="00000000011000000001110000000011" foes="00000000011000000001110000000011" cont="0"/>
    </junction>
    <junction id="J01" type="priority" x="0.00" y="100.00" incLanes="J02_J01_0 J02_J01_1 J11_J01_0 J11_J01_1 J00_J01_0 J00_J01_1 in_w1_0 in_w1_1" intLanes=":J01_0_0 :J01_0_1 :J01_2_0 :J01_2_1 :J01_2_2 :J01_32_0 :J01_33_0 :J01_34_0 :J01_8_0 :J01_8_1 :J01_10_0 :J01_10_1 :J01_10_2 :J01_13_0 :J01_13_1 :J01_15_0 :J01_16_0 :J01_16_1 :J01_18_0 :J01_18_1 :J01_18_2 :J01_35_0 :J01_36_0 :J01_37_0 :J01_24_0 :J01_24_1 :J01_26_0 :J01_26_1 :J01_26_2 :J01_29_0 :J01_29_1 :J01_31_0" shape="-7.00,111.00 7.00,111.00 7.44,108.78 8.00,108.00 8.78,107.44 9.78,107.11 11.00,107.00 11.00,93.00 8.78,92.56 8.00,92.00 7.44,91.22 7.11,90.22 7.00,89.00 -7.00,89.00 -7.44,91.22 -8.00,92.00 -8.78,92.56 -9.78,92.89 -11.00,93.00 -11.00,107.00 -8.78,107.44 -8.00,108.00 -7.44,108.78 -7.11,109.78">
        <request index="0"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000000" foes="01111111111000000111110000000000" cont="0"/>
        <request index="3"  response="00000000000000000000000000010000" foes="01111111111000000111110000010000" cont="0"/>
        <request index="4"  response="00000000000000000000000000000000" foes="01111111111000000111110000001000" cont="0"/>
        <request index="5"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="6"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="7"  response="01100000000111000000001100000000" foes="01100000000111000000001100000000" cont="1"/>
        <request index="8"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="9"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="10" response="00000000011111000000000001111111" foes="11100000011111000000000001111111" cont="0"/>
        <request index="11" response="00000000011111000001000001111111" foes="11100000011111000001000001111111" cont="0"/>
        <request index="12" response="00000000011111000000000001111111" foes="11100000011111000000100001111111" cont="0"/>
        <request index="13" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="14" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="15" response="00011100000000110000000001100000" foes="00011100000000110000000001100000" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="18" response="00000000000000000000000000000000" foes="01111100000000000111111111100000" cont="0"/>
        <request index="19" response="00000000000100000000000000000000" foes="01111100000100000111111111100000" cont="0"/>
        <request index="20" response="00000000000000000000000000000000" foes="01111100000010000111111111100000" cont="0"/>
        <request index="21" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="22" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="23" response="00000011000000000110000000011100" foes="00000011000000000110000000011100" cont="1"/>
        <request index="24" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="25" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="26" response="00000000011111110000000001111100" foes="00000000011111111110000001111100" cont="0"/>
        <request index="27" response="00010000011111110000000001111100" foes="00010000011111111110000001111100" cont="0"/>
        <request index="28" response="00000000011111110000000001111100" foes="00001000011111111110000001111100" cont="0"/>
        <request index="29" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="30" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="31" response="00000000011000000001110000000011" foes="00000000011000000001110000000011" cont="0"/>
    </junction>
    <junction id="J02" type="priority" x="0.00" y="200.00" incLanes="J03_J02_0 J03_J02_1 J12_J02_0 J12_J02_1 J01_J02_0 J01_J02_1 in_w2_0 in_w2_1" intLanes=":J02_0_0 :J02_0_1 :J02_2_0 :J02_2_1 :J02_2_2 :J02_32_0 :J02_33_0 :J02_34_0 :J02_8_0 :J02_8_1 :J02_10_0 :J02_10_1 :J02_10_2 :J02_13_0 :J02_13_1 :J02_15_0 :J02_16_0 :J02_16_1 :J02_18_0 :J02_18_1 :J02_18_2 :J02_35_0 :J02_36_0 :J02_37_0 :J02_24_0 :J02_24_1 :J02_26_0 :J02_26_1 :J02_26_2 :J02_29_0 :J02_29_1 :J02_31_0" shape="-7.00,211.00 7.00,211.00 7.44,208.78 8.00,208.00 8.78,207.44 9.78,207.11 11.00,207.00 11.00,193.00 8.78,192.56 8.00,192.00 7.44,191.22 7.11,190.22 7.00,189.00 -7.00,189.00 -7.44,191.22 -8.00,192.00 -8.78,192.56 -9.78,192.89 -11.00,193.00 -11.00,207.00 -8.78,207.44 -8.00,208.00 -7.44,208.78 -7.11,209.78">
        <request index="0"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000000" foes="01111111111000000111110000000000" cont="0"/>
        <request index="3"  response="00000000000000000000000000010000" foes="01111111111000000111110000010000" cont="0"/>
        <request index="4"  response="00000000000000000000000000000000" foes="01111111111000000111110000001000" cont="0"/>
        <request index="5"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="6"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="7"  response="01100000000111000000001100000000" foes="01100000000111000000001100000000" cont="1"/>
        <request index="8"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="9"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="10" response="00000000011111000000000001111111" foes="11100000011111000000000001111111" cont="0"/>
        <request index="11" response="00000000011111000001000001111111" foes="11100000011111000001000001111111" cont="0"/>
        <request index="12" response="00000000011111000000000001111111" foes="11100000011111000000100001111111" cont="0"/>
        <request index="13" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="14" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="15" response="00011100000000110000000001100000" foes="00011100000000110000000001100000" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="18" response="00000000000000000000000000000000" foes="01111100000000000111111111100000" cont="0"/>
        <request index="19" response="00000000000100000000000000000000" foes="01111100000100000111111111100000" cont="0"/>
        <request index="20" response="00000000000000000000000000000000" foes="01111100000010000111111111100000" cont="0"/>
        <request index="21" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="22" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="23" response="00000011000000000110000000011100" foes="00000011000000000110000000011100" cont="1"/>
        <request index="24" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="25" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="26" response="00000000011111110000000001111100" foes="00000000011111111110000001111100" cont="0"/>
        <request index="27" response="00010000011111110000000001111100" foes="00010000011111111110000001111100" cont="0"/>
        <request index="28" response="00000000011111110000000001111100" foes="00001000011111111110000001111100" cont="0"/>
        <request index="29" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="30" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="31" response="00000000011000000001110000000011" foes="00000000011000000001110000000011" cont="0"/>
    </junction>
    <junction id="J03" type="priority" x="0.00" y="300.00" incLanes="in_n0_0 in_n0_1 J13_J03_0 J13_J03_1 J02_J03_0 J02_J03_1 in_w3_0 in_w3_1" intLanes=":J03_0_0 :J03_0_1 :J03_2_0 :J03_2_1 :J03_2_2 :J03_32_0 :J03_33_0 :J03_34_0 :J03_8_0 :J03_8_1 :J03_10_0 :J03_10_1 :J03_10_2 :J03_13_0 :J03_13_1 :J03_15_0 :J03_16_0 :J03_16_1 :J03_18_0 :J03_18_1 :J03_18_2 :J03_35_0 :J03_36_0 :J03_37_0 :J03_24_0 :J03_24_1 :J03_26_0 :J03_26_1 :J03_26_2 :J03_29_0 :J03_29_1 :J03_31_0" shape="-7.00,311.00 7.00,311.00 7.44,308.78 8.00,308.00 8.78,307.44 9.78,307.11 11.00,307.00 11.00,293.00 8.78,292.56 8.00,292.00 7.44,291.22 7.11,290.22 7.00,289.00 -7.00,289.00 -7.44,291.22 -8.00,292.00 -8.78,292.56 -9.78,292.89 -11.00,293.00 -11.00,307.00 -8.78,307.44 -8.00,308.00 -7.44,308.78 -7.11,309.78">
        <request index="0"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000000" foes="01111111111000000111110000000000" cont="0"/>
        <request index="3"  response="00000000000000000000000000010000" foes="01111111111000000111110000010000" cont="0"/>
        <request index="4"  response="00000000000000000000000000000000" foes="01111111111000000111110000001000" cont="0"/>
        <request index="5"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="6"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="7"  response="01100000000111000000001100000000" foes="01100000000111000000001100000000" cont="1"/>
        <request index="8"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="9"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="10" response="00000000011111000000000001111111" foes="11100000011111000000000001111111" cont="0"/>
        <request index="11" response="00000000011111000001000001111111" foes="11100000011111000001000001111111" cont="0"/>
        <request index="12" response="00000000011111000000000001111111" foes="11100000011111000000100001111111" cont="0"/>
        <request index="13" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="14" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="15" response="00011100000000110000000001100000" foes="00011100000000110000000001100000" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="18" response="00000000000000000000000000000000" foes="01111100000000000111111111100000" cont="0"/>
        <request index="19" response="00000000000100000000000000000000" foes="01111100000100000111111111100000" cont="0"/>
        <request index="20" response="00000000000000000000000000000000" foes="01111100000010000111111111100000" cont="0"/>
        <request index="21" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="22" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="23" response="00000011000000000110000000011100" foes="00000011000000000110000000011100" cont="1"/>
        <request index="24" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="25" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="26" response="00000000011111110000000001111100" foes="00000000011111111110000001111100" cont="0"/>
        <request index="27" response="00010000011111110000000001111100" foes="00010000011111111110000001111100" cont="0"/>
        <request index="28" response="00000000011111110000000001111100" foes="00001000011111111110000001111100" cont="0"/>
        <request index="29" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="30" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="31" response="00000000011000000001110000000011" foes="00000000011000000001110000000011" cont="0"/>
    </junction>
    <junction id="J10" type="priority" x="100.00" y="0.00" incLanes="J11_J10_0 J11_J10_1 J20_J10_0 J20_J10_1 in_s1_0 in_s1_1 J00_J10_0 J00_J10_1" intLanes=":J10_0_0 :J10_0_1 :J10_2_0 :J10_2_1 :J10_2_2 :J10_32_0 :J10_33_0 :J10_34_0 :J10_8_0 :J10_8_1 :J10_10_0 :J10_10_1 :J10_10_2 :J10_13_0 :J10_13_1 :J10_15_0 :J10_16_0 :J10_16_1 :J10_18_0 :J10_18_1 :J10_18_2 :J10_35_0 :J10_36_0 :J10_37_0 :J10_24_0 :J10_24_1 :J10_26_0 :J10_26_1 :J10_26_2 :J10_29_0 :J10_29_1 :J10_31_0" shape="93.00,11.00 107.00,11.00 107.44,8.78 108.00,8.00 108.78,7.44 109.78,7.11 111.00,7.00 111.00,-7.00 108.78,-7.44 108.00,-8.00 107.44,-8.78 107.11,-9.78 107.00,-11.00 93.00,-11.00 92.56,-8.78 92.00,-8.00 91.22,-7.44 90.22,-7.11 89.00,-7.00 89.00,7.00 91.22,7.44 92.00,8.00 92.56,8.78 92.89,9.78">
        <request index="0"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000000" foes="01111111111000000111110000000000" cont="0"/>
        <request index="3"  response="00000000000000000000000000010000" foes="01111111111000000111110000010000" cont="0"/>
        <request index="4"  response="00000000000000000000000000000000" foes="01111111111000000111110000001000" cont="0"/>
        <request index="5"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="6"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="7"  response="01100000000111000000001100000000" foes="01100000000111000000001100000000" cont="1"/>
        <request index="8"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="9"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="10" response="00000000011111000000000001111111" foes="11100000011111000000000001111111" cont="0"/>
        <request index="11" response="00000000011111000001000001111111" foes="11100000011111000001000001111111" cont="0"/>
        <request index="12" response="00000000011111000000000001111111" foes="11100000011111000000100001111111" cont="0"/>
        <request index="13" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="14" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="15" response="00011100000000110000000001100000" foes="00011100000000110000000001100000" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="18" response="00000000000000000000000000000000" foes="01111100000000000111111111100000" cont="0"/>
        <request index="19" response="00000000000100000000000000000000" foes="01111100000100000111111111100000" cont="0"/>
        <request index="20" response="00000000000000000000000000000000" foes="01111100000010000111111111100000" cont="0"/>
        <request index="21" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="22" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="23" response="00000011000000000110000000011100" foes="00000011000000000110000000011100" cont="1"/>
        <request index="24" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="25" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="26" response="00000000011111110000000001111100" foes="00000000011111111110000001111100" cont="0"/>
        <request index="27" response="00010000011111110000000001111100" foes="00010000011111111110000001111100" cont="0"/>
        <request index="28" response="00000000011111110000000001111100" foes="00001000011111111110000001111100" cont="0"/>
        <request index="29" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="30" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="31" response="00000000011000000001110000000011" foes="00000000011000000001110000000011" cont="0"/>
    </junction>
    <junction id="J11" type="priority" x="100.00" y="100.00" incLanes="J12_J11_0 J12_J11_1 J21_J11_0 J21_J11_1 J10_J11_0 J10_J11_1 J01_J11_0 J01_J11_1" intLanes=":J11_0_0 :J11_0_1 :J11_2_0 :J11_2_1 :J11_2_2 :J11_32_0 :J11_33_0 :J11_34_0 :J11_8_0 :J11_8_1 :J11_10_0 :J11_10_1 :J11_10_2 :J11_13_0 :J11_13_1 :J11_15_0 :J11_16_0 :J11_16_1 :J11_18_0 :J11_18_1 :J11_18_2 :J11_35_0 :J11_36_0 :J11_37_0 :J11_24_0 :J11_24_1 :J11_26_0 :J11_26_1 :J11_26_2 :J11_29_0 :J11_29_1 :J11_31_0" shape="93.00,111.00 107.00,111.00 107.44,108.78 108.00,108.00 108.78,107.44 109.78,107.11 111.00,107.00 111.00,93.00 108.78,92.56 108.00,92.00 107.44,91.22 107.11,90.22 107.00,89.00 93.00,89.00 92.56,91.22 92.00,92.00 91.22,92.56 90.22,92.89 89.00,93.00 89.00,107.00 91.22,107.44 92.00,108.00 92.56,108.78 92.89,109.78">
        <request index="0"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000000" foes="01111111111000000111110000000000" cont="0"/>
        <request index="3"  response="00000000000000000000000000010000" foes="01111111111000000111110000010000" cont="0"/>
        <request index="4"  response="00000000000000000000000000000000" foes="01111111111000000111110000001000" cont="0"/>
        <request index="5"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="6"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="7"  response="01100000000111000000001100000000" foes="01100000000111000000001100000000" cont="1"/>
        <request index="8"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="9"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="10" response="00000000011111000000000001111111" foes="11100000011111000000000001111111" cont="0"/>
        <request index="11" response="00000000011111000001000001111111" foes="11100000011111000001000001111111" cont="0"/>
        <request index="12" response="00000000011111000000000001111111" foes="11100000011111000000100001111111" cont="0"/>
        <request index="13" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="14" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="15" response="00011100000000110000000001100000" foes="00011100000000110000000001100000" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="18" response="00000000000000000000000000000000" foes="01111100000000000111111111100000" cont="0"/>
        <request index="19" response="00000000000100000000000000000000" foes="01111100000100000111111111100000" cont="0"/>
        <request index="20" response="00000000000000000000000000000000" foes="01111100000010000111111111100000" cont="0"/>
        <request index="21" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="22" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="23" response="00000011000000000110000000011100" foes="00000011000000000110000000011100" cont="1"/>
        <request index="24" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="25" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="26" response="00000000011111110000000001111100" foes="00000000011111111110000001111100" cont="0"/>
        <request index="27" response="00010000011111110000000001111100" foes="00010000011111111110000001111100" cont="0"/>
        <request index="28" response="00000000011111110000000001111100" foes="00001000011111111110000001111100" cont="0"/>
        <request index="29" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="30" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="31" response="00000000011000000001110000000011" foes="00000000011000000001110000000011" cont="0"/>
    </junction>
    <junction id="J12" type="priority" x="100.00" y="200.00" incLanes="J13_J12_0 J13_J12_1 J22_J12_0 J22_J12_1 J11_J12_0 J11_J12_1 J02_J12_0 J02_J12_1" intLanes=":J12_0_0 :J12_0_1 :J12_2_0 :J12_2_1 :J12_2_2 :J12_32_0 :J12_33_0 :J12_34_0 :J12_8_0 :J12_8_1 :J12_10_0 :J12_10_1 :J12_10_2 :J12_13_0 :J12_13_1 :J12_15_0 :J12_16_0 :J12_16_1 :J12_18_0 :J12_18_1 :J12_18_2 :J12_35_0 :J12_36_0 :J12_37_0 :J12_24_0 :J12_24_1 :J12_26_0 :J12_26_1 :J12_26_2 :J12_29_0 :J12_29_1 :J12_31_0" shape="93.00,211.00 107.00,211.00 107.44,208.78 108.00,208.00 108.78,207.44 109.78,207.11 111.00,207.00 111.00,193.00 108.78,192.56 108.00,192.00 107.44,191.22 107.11,190.22 107.00,189.00 93.00,189.00 92.56,191.22 92.00,192.00 91.22,192.56 90.22,192.89 89.00,193.00 89.00,207.00 91.22,207.44 92.00,208.00 92.56,208.78 92.89,209.78">
        <request index="0"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000000" foes="01111111111000000111110000000000" cont="0"/>
        <request index="3"  response="00000000000000000000000000010000" foes="01111111111000000111110000010000" cont="0"/>
        <request index="4"  response="00000000000000000000000000000000" foes="01111111111000000111110000001000" cont="0"/>
        <request index="5"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="6"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="7"  response="01100000000111000000001100000000" foes="01100000000111000000001100000000" cont="1"/>
        <request index="8"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="9"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="10" response="00000000011111000000000001111111" foes="11100000011111000000000001111111" cont="0"/>
        <request index="11" response="00000000011111000001000001111111" foes="11100000011111000001000001111111" cont="0"/>
        <request index="12" response="00000000011111000000000001111111" foes="11100000011111000000100001111111" cont="0"/>
        <request index="13" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="14" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="15" response="00011100000000110000000001100000" foes="00011100000000110000000001100000" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="18" response="00000000000000000000000000000000" foes="01111100000000000111111111100000" cont="0"/>
        <request index="19" response="00000000000100000000000000000000" foes="01111100000100000111111111100000" cont="0"/>
        <request index="20" response="00000000000000000000000000000000" foes="01111100000010000111111111100000" cont="0"/>
        <request index="21" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="22" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="23" response="00000011000000000110000000011100" foes="00000011000000000110000000011100" cont="1"/>
        <request index="24" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="25" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="26" response="00000000011111110000000001111100" foes="00000000011111111110000001111100" cont="0"/>
        <request index="27" response="00010000011111110000000001111100" foes="00010000011111111110000001111100" cont="0"/>
        <request index="28" response="00000000011111110000000001111100" foes="00001000011111111110000001111100" cont="0"/>
        <request index="29" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="30" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="31" response="00000000011000000001110000000011" foes="00000000011000000001110000000011" cont="0"/>
    </junction>
    <junction id="J13" type="priority" x="100.00" y="300.00" incLanes="in_n1_0 in_n1_1 J23_J13_0 J23_J13_1 J12_J13_0 J12_J13_1 J03_J13_0 J03_J13_1" intLanes=":J13_0_0 :J13_0_1 :J13_2_0 :J13_2_1 :J13_2_2 :J13_32_0 :J13_33_0 :J13_34_0 :J13_8_0 :J13_8_1 :J13_10_0 :J13_10_1 :J13_10_2 :J13_13_0 :J13_13_1 :J13_15_0 :J13_16_0 :J13_16_1 :J13_18_0 :J13_18_1 :J13_18_2 :J13_35_0 :J13_36_0 :J13_37_0 :J13_24_0 :J13_24_1 :J13_26_0 :J13_26_1 :J13_26_2 :J13_29_0 :J13_29_1 :J13_31_0" shape="93.00,311.00 107.00,311.00 107.44,308.78 108.00,308.00 108.78,307.44 109.78,307.11 111.00,307.00 111.00,293.00 108.78,292.56 108.00,292.00 107.44,291.22 107.11,290.22 107.00,289.00 93.00,289.00 92.56,291.22 92.00,292.00 91.22,292.56 90.22,292.89 89.00,293.00 89.00,307.00 91.22,307.44 92.00,308.00 92.56,308.78 92.89,309.78">
        <request index="0"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000000" foes="01111111111000000111110000000000" cont="0"/>
        <request index="3"  response="00000000000000000000000000010000" foes="01111111111000000111110000010000" cont="0"/>
        <request index="4"  response="00000000000000000000000000000000" foes="01111111111000000111110000001000" cont="0"/>
        <request index="5"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="6"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="7"  response="01100000000111000000001100000000" foes="01100000000111000000001100000000" cont="1"/>
        <request index="8"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="9"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="10" response="00000000011111000000000001111111" foes="11100000011111000000000001111111" cont="0"/>
        <request index="11" response="00000000011111000001000001111111" foes="11100000011111000001000001111111" cont="0"/>
        <request index="12" response="00000000011111000000000001111111" foes="11100000011111000000100001111111" cont="0"/>
        <request index="13" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="14" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="15" response="00011100000000110000000001100000" foes="00011100000000110000000001100000" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="18" response="00000000000000000000000000000000" foes="01111100000000000111111111100000" cont="0"/>
        <request index="19" response="00000000000100000000000000000000" foes="01111100000100000111111111100000" cont="0"/>
        <request index="20" response="00000000000000000000000000000000" foes="01111100000010000111111111100000" cont="0"/>
        <request index="21" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="22" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="23" response="00000011000000000110000000011100" foes="00000011000000000110000000011100" cont="1"/>
        <request index="24" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="25" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="26" response="00000000011111110000000001111100" foes="00000000011111111110000001111100" cont="0"/>
        <request index="27" response="00010000011111110000000001111100" foes="00010000011111111110000001111100" cont="0"/>
        <request index="28" response="00000000011111110000000001111100" foes="00001000011111111110000001111100" cont="0"/>
        <request index="29" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="30" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="31" response="00000000011000000001110000000011" foes="00000000011000000001110000000011" cont="0"/>
    </junction>
    <junction id="J20" type="priority" x="200.00" y="0.00" incLanes="J21_J20_0 J21_J20_1 J30_J20_0 J30_J20_1 in_s2_0 in_s2_1 J10_J20_0 J10_J20_1" intLanes=":J20_0_0 :J20_0_1 :J20_2_0 :J20_2_1 :J20_2_2 :J20_32_0 :J20_33_0 :J20_34_0 :J20_8_0 :J20_8_1 :J20_10_0 :J20_10_1 :J20_10_2 :J20_13_0 :J20_13_1 :J20_15_0 :J20_16_0 :J20_16_1 :J20_18_0 :J20_18_1 :J20_18_2 :J20_35_0 :J20_36_0 :J20_37_0 :J20_24_0 :J20_24_1 :J20_26_0 :J20_26_1 :J20_26_2 :J20_29_0 :J20_29_1 :J20_31_0" shape="193.00,11.00 207.00,11.00 207.44,8.78 208.00,8.00 208.78,7.44 209.78,7.11 211.00,7.00 211.00,-7.00 208.78,-7.44 208.00,-8.00 207.44,-8.78 207.11,-9.78 207.00,-11.00 193.00,-11.00 192.56,-8.78 192.00,-8.00 191.22,-7.44 190.22,-7.11 189.00,-7.00 189.00,7.00 191.22,7.44 192.00,8.00 192.56,8.78 192.89,9.78">
        <request index="0"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000000" foes="01111111111000000111110000000000" cont="0"/>
        <request index="3"  response="00000000000000000000000000010000" foes="01111111111000000111110000010000" cont="0"/>
        <request index="4"  response="00000000000000000000000000000000" foes="01111111111000000111110000001000" cont="0"/>
        <request index="5"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="6"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="7"  response="01100000000111000000001100000000" foes="01100000000111000000001100000000" cont="1"/>
        <request index="8"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="9"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="10" response="00000000011111000000000001111111" foes="11100000011111000000000001111111" cont="0"/>
        <request index="11" response="00000000011111000001000001111111" foes="11100000011111000001000001111111" cont="0"/>
        <request index="12" response="00000000011111000000000001111111" foes="11100000011111000000100001111111" cont="0"/>
        <request index="13" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="14" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="15" response="00011100000000110000000001100000" foes="00011100000000110000000001100000" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="18" response="00000000000000000000000000000000" foes="01111100000000000111111111100000" cont="0"/>
        <request index="19" response="00000000000100000000000000000000" foes="01111100000100000111111111100000" cont="0"/>
        <request index="20" response="00000000000000000000000000000000" foes="01111100000010000111111111100000" cont="0"/>
        <request index="21" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="22" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="23" response="00000011000000000110000000011100" foes="00000011000000000110000000011100" cont="1"/>
        <request index="24" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="25" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="26" response="00000000011111110000000001111100" foes="00000000011111111110000001111100" cont="0"/>
        <request index="27" response="00010000011111110000000001111100" foes="00010000011111111110000001111100" cont="0"/>
        <request index="28" response="00000000011111110000000001111100" foes="00001000011111111110000001111100" cont="0"/>
        <request index="29" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="30" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="31" response="00000000011000000001110000000011" foes="00000000011000000001110000000011" cont="0"/>
    </junction>
    <junction id="J21" type="priority" x="200.00" y="100.00" incLanes="J22_J21_0 J22_J21_1 J31_J21_0 J31_J21_1 J20_J21_0 J20_J21_1 J11_J21_0 J11_J21_1" intLanes=":J21_0_0 :J21_0_1 :J21_2_0 :J21_2_1 :J21_2_2 :J21_32_0 :J21_33_0 :J21_34_0 :J21_8_0 :J21_8_1 :J21_10_0 :J21_10_1 :J21_10_2 :J21_13_0 :J21_13_1 :J21_15_0 :J21_16_0 :J21_16_1 :J21_18_0 :J21_18_1 :J21_18_2 :J21_35_0 :J21_36_0 :J21_37_0 :J21_24_0 :J21_24_1 :J21_26_0 :J21_26_1 :J21_26_2 :J21_29_0 :J21_29_1 :J21_31_0" shape="193.00,111.00 207.00,111.00 207.44,108.78 208.00,108.00 208.78,107.44 209.78,107.11 211.00,107.00 211.00,93.00 208.78,92.56 208.00,92.00 207.44,91.22 207.11,90.22 207.00,89.00 193.00,89.00 192.56,91.22 192.00,92.00 191.22,92.56 190.22,92.89 189.00,93.00 189.00,107.00 191.22,107.44 192.00,108.00 192.56,108.78 192.89,109.78">
        <request index="0"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000000" foes="01111111111000000111110000000000" cont="0"/>
        <request index="3"  response="00000000000000000000000000010000" foes="01111111111000000111110000010000" cont="0"/>
        <request index="4"  response="00000000000000000000000000000000" foes="01111111111000000111110000001000" cont="0"/>
        <request index="5"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="6"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="7"  response="01100000000111000000001100000000" foes="01100000000111000000001100000000" cont="1"/>
        <request index="8"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="9"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="10" response="00000000011111000000000001111111" foes="11100000011111000000000001111111" cont="0"/>
        <request index="11" response="00000000011111000001000001111111" foes="11100000011111000001000001111111" cont="0"/>
        <request index="12" response="00000000011111000000000001111111" foes="11100000011111000000100001111111" cont="0"/>
        <request index="13" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="14" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="15" response="00011100000000110000000001100000" foes="00011100000000110000000001100000" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="18" response="00000000000000000000000000000000" foes="01111100000000000111111111100000" cont="0"/>
        <request index="19" response="00000000000100000000000000000000" foes="01111100000100000111111111100000" cont="0"/>
        <request index="20" response="00000000000000000000000000000000" foes="01111100000010000111111111100000" cont="0"/>
        <request index="21" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="22" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="23" response="00000011000000000110000000011100" foes="00000011000000000110000000011100" cont="1"/>
        <request index="24" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="25" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="26" response="00000000011111110000000001111100" foes="00000000011111111110000001111100" cont="0"/>
        <request index="27" response="00010000011111110000000001111100" foes="00010000011111111110000001111100" cont="0"/>
        <request index="28" response="00000000011111110000000001111100" foes="00001000011111111110000001111100" cont="0"/>
        <request index="29" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="30" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="31" response="00000000011000000001110000000011" foes="00000000011000000001110000000011" cont="0"/>
    </junction>
    <junction id="J22" type="priority" x="200.00" y="200.00" incLanes="J23_J22_0 J23_J22_1 J32_J22_0 J32_J22_1 J21_J22_0 J21_J22_1 J12_J22_0 J12_J22_1" intLanes=":J22_0_0 :J22_0_1 :J22_2_0 :J22_2_1 :J22_2_2 :J22_32_0 :J22_33_0 :J22_34_0 :J22_8_0 :J22_8_1 :J22_10_0 :J22_10_1 :J22_10_2 :J22_13_0 :J22_13_1 :J22_15_0 :J22_16_0 :J22_16_1 :J22_18_0 :J22_18_1 :J22_18_2 :J22_35_0 :J22_36_0 :J22_37_0 :J22_24_0 :J22_24_1 :J22_26_0 :J22_26_1 :J22_26_2 :J22_29_0 :J22_29_1 :J22_31_0" shape="193.00,211.00 207.00,211.00 207.44,208.78 208.00,208.00 208.78,207.44 209.78,207.11 211.00,207.00 211.00,193.00 208.78,192.56 208.00,192.00 207.44,191.22 207.11,190.22 207.00,189.00 193.00,189.00 192.56,191.22 192.00,192.00 191.22,192.56 190.22,192.89 189.00,193.00 189.00,207.00 191.22,207.44 192.00,208.00 192.56,208.78 192.89,209.78">
        <request index="0"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000000" foes="01111111111000000111110000000000" cont="0"/>
        <request index="3"  response="00000000000000000000000000010000" foes="01111111111000000111110000010000" cont="0"/>
        <request index="4"  response="00000000000000000000000000000000" foes="01111111111000000111110000001000" cont="0"/>
        <request index="5"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="6"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="7"  response="01100000000111000000001100000000" foes="01100000000111000000001100000000" cont="1"/>
        <request index="8"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="9"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="10" response="00000000011111000000000001111111" foes="11100000011111000000000001111111" cont="0"/>
        <request index="11" response="00000000011111000001000001111111" foes="11100000011111000001000001111111" cont="0"/>
        <request index="12" response="00000000011111000000000001111111" foes="11100000011111000000100001111111" cont="0"/>
        <request index="13" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="14" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="15" response="00011100000000110000000001100000" foes="00011100000000110000000001100000" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="18" response="00000000000000000000000000000000" foes="01111100000000000111111111100000" cont="0"/>
        <request index="19" response="00000000000100000000000000000000" foes="01111100000100000111111111100000" cont="0"/>
        <request index="20" response="00000000000000000000000000000000" foes="01111100000010000111111111100000" cont="0"/>
        <request index="21" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="22" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="23" response="00000011000000000110000000011100" foes="00000011000000000110000000011100" cont="1"/>
        <request index="24" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="25" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="26" response="00000000011111110000000001111100" foes="00000000011111111110000001111100" cont="0"/>
        <request index="27" response="00010000011111110000000001111100" foes="00010000011111111110000001111100" cont="0"/>
        <request index="28" response="00000000011111110000000001111100" foes="00001000011111111110000001111100" cont="0"/>
        <request index="29" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="30" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="31" response="00000000011000000001110000000011" foes="00000000011000000001110000000011" cont="0"/>
    </junction>
    <junction id="J23" type="priority" x="200.00" y="300.00" incLanes="in_n2_0 in_n2_1 J33_J23_0 J33_J23_1 J22_J23_0 J22_J23_1 J13_J23_0 J13_J23_1" intLanes=":J23_0_0 :J23_0_1 :J23_2_0 :J23_2_1 :J23_2_2 :J23_32_0 :J23_33_0 :J23_34_0 :J23_8_0 :J23_8_1 :J23_10_0 :J23_10_1 :J23_10_2 :J23_13_0 :J23_13_1 :J23_15_0 :J23_16_0 :J23_16_1 :J23_18_0 :J23_18_1 :J23_18_2 :J23_35_0 :J23_36_0 :J23_37_0 :J23_24_0 :J23_24_1 :J23_26_0 :J23_26_1 :J23_26_2 :J23_29_0 :J23_29_1 :J23_31_0" shape="193.00,311.00 207.00,311.00 207.44,308.78 208.00,308.00 208.78,307.44 209.78,307.11 211.00,307.00 211.00,293.00 208.78,292.56 208.00,292.00 207.44,291.22 207.11,290.22 207.00,289.00 193.00,289.00 192.56,291.22 192.00,292.00 191.22,292.56 190.22,292.89 189.00,293.00 189.00,307.00 191.22,307.44 192.00,308.00 192.56,308.78 192.89,309.78">
        <request index="0"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000000" foes="01111111111000000111110000000000" cont="0"/>
        <request index="3"  response="00000000000000000000000000010000" foes="01111111111000000111110000010000" cont="0"/>
        <request index="4"  response="00000000000000000000000000000000" foes="01111111111000000111110000001000" cont="0"/>
        <request index="5"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="6"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="7"  response="01100000000111000000001100000000" foes="01100000000111000000001100000000" cont="1"/>
        <request index="8"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="9"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="10" response="00000000011111000000000001111111" foes="11100000011111000000000001111111" cont="0"/>
        <request index="11" response="00000000011111000001000001111111" foes="11100000011111000001000001111111" cont="0"/>
        <request index="12" response="00000000011111000000000001111111" foes="11100000011111000000100001111111" cont="0"/>
        <request index="13" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="14" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="15" response="00011100000000110000000001100000" foes="00011100000000110000000001100000" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="18" response="00000000000000000000000000000000" foes="01111100000000000111111111100000" cont="0"/>
        <request index="19" response="00000000000100000000000000000000" foes="01111100000100000111111111100000" cont="0"/>
        <request index="20" response="00000000000000000000000000000000" foes="01111100000010000111111111100000" cont="0"/>
        <request index="21" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="22" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="23" response="00000011000000000110000000011100" foes="00000011000000000110000000011100" cont="1"/>
        <request index="24" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="25" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="26" response="00000000011111110000000001111100" foes="00000000011111111110000001111100" cont="0"/>
        <request index="27" response="00010000011111110000000001111100" foes="00010000011111111110000001111100" cont="0"/>
        <request index="28" response="00000000011111110000000001111100" foes="00001000011111111110000001111100" cont="0"/>
        <request index="29" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="30" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="31" response="00000000011000000001110000000011" foes="00000000011000000001110000000011" cont="0"/>
    </junction>
    <junction id="J30" type="priority" x="300.00" y="0.00" incLanes="J31_J30_0 J31_J30_1 in_e0_0 in_e0_1 in_s3_0 in_s3_1 J20_J30_0 J20_J30_1" intLanes=":J30_0_0 :J30_0_1 :J30_2_0 :J30_2_1 :J30_2_2 :J30_32_0 :J30_33_0 :J30_34_0 :J30_8_0 :J30_8_1 :J30_10_0 :J30_10_1 :J30_10_2 :J30_13_0 :J30_13_1 :J30_15_0 :J30_16_0 :J30_16_1 :J30_18_0 :J30_18_1 :J30_18_2 :J30_35_0 :J30_36_0 :J30_37_0 :J30_24_0 :J30_24_1 :J30_26_0 :J30_26_1 :J30_26_2 :J30_29_0 :J30_29_1 :J30_31_0" shape="293.00,11.00 307.00,11.00 307.44,8.78 308.00,8.00 308.78,7.44 309.78,7.11 311.00,7.00 311.00,-7.00 308.78,-7.44 308.00,-8.00 307.44,-8.78 307.11,-9.78 307.00,-11.00 293.00,-11.00 292.56,-8.78 292.00,-8.00 291.22,-7.44 290.22,-7.11 289.00,-7.00 289.00,7.00 291.22,7.44 292.00,8.00 292.56,8.78 292.89,9.78">
        <request index="0"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000000" foes="01111111111000000111110000000000" cont="0"/>
        <request index="3"  response="00000000000000000000000000010000" foes="01111111111000000111110000010000" cont="0"/>
        <request index="4"  response="00000000000000000000000000000000" foes="01111111111000000111110000001000" cont="0"/>
        <request index="5"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="6"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="7"  response="01100000000111000000001100000000" foes="01100000000111000000001100000000" cont="1"/>
        <request index="8"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="9"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="10" response="00000000011111000000000001111111" foes="11100000011111000000000001111111" cont="0"/>
        <request index="11" response="00000000011111000001000001111111" foes="11100000011111000001000001111111" cont="0"/>
        <request index="12" response="00000000011111000000000001111111" foes="11100000011111000000100001111111" cont="0"/>
        <request index="13" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="14" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="15" response="00011100000000110000000001100000" foes="00011100000000110000000001100000" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="18" response="00000000000000000000000000000000" foes="01111100000000000111111111100000" cont="0"/>
        <request index="19" response="00000000000100000000000000000000" foes="01111100000100000111111111100000" cont="0"/>
        <request index="20" response="00000000000000000000000000000000" foes="01111100000010000111111111100000" cont="0"/>
        <request index="21" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="22" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="23" response="00000011000000000110000000011100" foes="00000011000000000110000000011100" cont="1"/>
        <request index="24" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="25" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="26" response="00000000011111110000000001111100" foes="00000000011111111110000001111100" cont="0"/>
        <request index="27" response="00010000011111110000000001111100" foes="00010000011111111110000001111100" cont="0"/>
        <request index="28" response="00000000011111110000000001111100" foes="00001000011111111110000001111100" cont="0"/>
        <request index="29" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="30" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="31" response="00000000011000000001110000000011" foes="00000000011000000001110000000011" cont="0"/>
    </junction>
    <junction id="J31" type="priority" x="300.00" y="100.00" incLanes="J32_J31_0 J32_J31_1 in_e1_0 in_e1_1 J30_J31_0 J30_J31_1 J21_J31_0 J21_J31_1" intLanes=":J31_0_0 :J31_0_1 :J31_2_0 :J31_2_1 :J31_2_2 :J31_32_0 :J31_33_0 :J31_34_0 :J31_8_0 :J31_8_1 :J31_10_0 :J31_10_1 :J31_10_2 :J31_13_0 :J31_13_1 :J31_15_0 :J31_16_0 :J31_16_1 :J31_18_0 :J31_18_1 :J31_18_2 :J31_35_0 :J31_36_0 :J31_37_0 :J31_24_0 :J31_24_1 :J31_26_0 :J31_26_1 :J31_26_2 :J31_29_0 :J31_29_1 :J31_31_0" shape="293.00,111.00 307.00,111.00 307.44,108.78 308.00,108.00 308.78,107.44 309.78,107.11 311.00,107.00 311.00,93.00 308.78,92.56 308.00,92.00 307.44,91.22 307.11,90.22 307.00,89.00 293.00,89.00 292.56,91.22 292.00,92.00 291.22,92.56 290.22,92.89 289.00,93.00 289.00,107.00 291.22,107.44 292.00,108.00 292.56,108.78 292.89,109.78">
        <request index="0"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000000" foes="01111111111000000111110000000000" cont="0"/>
        <request index="3"  response="00000000000000000000000000010000" foes="01111111111000000111110000010000" cont="0"/>
        <request index="4"  response="00000000000000000000000000000000" foes="01111111111000000111110000001000" cont="0"/>
        <request index="5"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="6"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="7"  response="01100000000111000000001100000000" foes="01100000000111000000001100000000" cont="1"/>
        <request index="8"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="9"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="10" response="00000000011111000000000001111111" foes="11100000011111000000000001111111" cont="0"/>
        <request index="11" response="00000000011111000001000001111111" foes="11100000011111000001000001111111" cont="0"/>
        <request index="12" response="00000000011111000000000001111111" foes="11100000011111000000100001111111" cont="0"/>
        <request index="13" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="14" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="15" response="00011100000000110000000001100000" foes="00011100000000110000000001100000" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="18" response="00000000000000000000000000000000" foes="01111100000000000111111111100000" cont="0"/>
        <request index="19" response="00000000000100000000000000000000" foes="01111100000100000111111111100000" cont="0"/>
        <request index="20" response="00000000000000000000000000000000" foes="01111100000010000111111111100000" cont="0"/>
        <request index="21" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="22" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="23" response="00000011000000000110000000011100" foes="00000011000000000110000000011100" cont="1"/>
        <request index="24" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="25" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="26" response="00000000011111110000000001111100" foes="00000000011111111110000001111100" cont="0"/>
        <request index="27" response="00010000011111110000000001111100" foes="00010000011111111110000001111100" cont="0"/>
        <request index="28" response="00000000011111110000000001111100" foes="00001000011111111110000001111100" cont="0"/>
        <request index="29" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="30" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="31" response="00000000011000000001110000000011" foes="00000000011000000001110000000011" cont="0"/>
    </junction>
    <junction id="J32" type="priority" x="300.00" y="200.00" incLanes="J33_J32_0 J33_J32_1 in_e2_0 in_e2_1 J31_J32_0 J31_J32_1 J22_J32_0 J22_J32_1" intLanes=":J32_0_0 :J32_0_1 :J32_2_0 :J32_2_1 :J32_2_2 :J32_32_0 :J32_33_0 :J32_34_0 :J32_8_0 :J32_8_1 :J32_10_0 :J32_10_1 :J32_10_2 :J32_13_0 :J32_13_1 :J32_15_0 :J32_16_0 :J32_16_1 :J32_18_0 :J32_18_1 :J32_18_2 :J32_35_0 :J32_36_0 :J32_37_0 :J32_24_0 :J32_24_1 :J32_26_0 :J32_26_1 :J32_26_2 :J32_29_0 :J32_29_1 :J32_31_0" shape="293.00,211.00 307.00,211.00 307.44,208.78 308.00,208.00 308.78,207.44 309.78,207.11 311.00,207.00 311.00,193.00 308.78,192.56 308.00,192.00 307.44,191.22 307.11,190.22 307.00,189.00 293.00,189.00 292.56,191.22 292.00,192.00 291.22,192.56 290.22,192.89 289.00,193.00 289.00,207.00 291.22,207.44 292.00,208.00 292.56,208.78 292.89,209.78">
        <request index="0"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000000" foes="01111111111000000111110000000000" cont="0"/>
        <request index="3"  response="00000000000000000000000000010000" foes="01111111111000000111110000010000" cont="0"/>
        <request index="4"  response="00000000000000000000000000000000" foes="01111111111000000111110000001000" cont="0"/>
        <request index="5"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="6"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="7"  response="01100000000111000000001100000000" foes="01100000000111000000001100000000" cont="1"/>
        <request index="8"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="9"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="10" response="00000000011111000000000001111111" foes="11100000011111000000000001111111" cont="0"/>
        <request index="11" response="00000000011111000001000001111111" foes="11100000011111000001000001111111" cont="0"/>
        <request index="12" response="00000000011111000000000001111111" foes="11100000011111000000100001111111" cont="0"/>
        <request index="13" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="14" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="15" response="00011100000000110000000001100000" foes="00011100000000110000000001100000" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="18" response="00000000000000000000000000000000" foes="01111100000000000111111111100000" cont="0"/>
        <request index="19" response="00000000000100000000000000000000" foes="01111100000100000111111111100000" cont="0"/>
        <request index="20" response="00000000000000000000000000000000" foes="01111100000010000111111111100000" cont="0"/>
        <request index="21" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="22" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="23" response="00000011000000000110000000011100" foes="00000011000000000110000000011100" cont="1"/>
        <request index="24" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="25" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="26" response="00000000011111110000000001111100" foes="00000000011111111110000001111100" cont="0"/>
        <request index="27" response="00010000011111110000000001111100" foes="00010000011111111110000001111100" cont="0"/>
        <request index="28" response="00000000011111110000000001111100" foes="00001000011111111110000001111100" cont="0"/>
        <request index="29" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="30" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="31" response="00000000011000000001110000000011" foes="00000000011000000001110000000011" cont="0"/>
    </junction>
    <junction id="J33" type="priority" x="300.00" y="300.00" incLanes="in_n3_0 in_n3_1 in_e3_0 in_e3_1 J32_J33_0 J32_J33_1 J23_J33_0 J23_J33_1" intLanes=":J33_0_0 :J33_0_1 :J33_2_0 :J33_2_1 :J33_2_2 :J33_32_0 :J33_33_0 :J33_34_0 :J33_8_0 :J33_8_1 :J33_10_0 :J33_10_1 :J33_10_2 :J33_13_0 :J33_13_1 :J33_15_0 :J33_16_0 :J33_16_1 :J33_18_0 :J33_18_1 :J33_18_2 :J33_35_0 :J33_36_0 :J33_37_0 :J33_24_0 :J33_24_1 :J33_26_0 :J33_26_1 :J33_26_2 :J33_29_0 :J33_29_1 :J33_31_0" shape="293.00,311.00 307.00,311.00 307.44,308.78 308.00,308.00 308.78,307.44 309.78,307.11 311.00,307.00 311.00,293.00 308.78,292.56 308.00,292.00 307.44,291.22 307.11,290.22 307.00,289.00 293.00,289.00 292.56,291.22 292.00,292.00 291.22,292.56 290.22,292.89 289.00,293.00 289.00,307.00 291.22,307.44 292.00,308.00 292.56,308.78 292.89,309.78">
        <request index="0"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="1"  response="00000000000000000000000000000000" foes="10000000011000000001110000000000" cont="0"/>
        <request index="2"  response="00000000000000000000000000000000" foes="01111111111000000111110000000000" cont="0"/>
        <request index="3"  response="00000000000000000000000000010000" foes="01111111111000000111110000010000" cont="0"/>
        <request index="4"  response="00000000000000000000000000000000" foes="01111111111000000111110000001000" cont="0"/>
        <request index="5"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="6"  response="00000000000111110000000000000000" foes="01111100000111111111110000000000" cont="1"/>
        <request index="7"  response="01100000000111000000001100000000" foes="01100000000111000000001100000000" cont="1"/>
        <request index="8"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="9"  response="00000000000111000000000000000000" foes="01100000000111000000000010000000" cont="0"/>
        <request index="10" response="00000000011111000000000001111111" foes="11100000011111000000000001111111" cont="0"/>
        <request index="11" response="00000000011111000001000001111111" foes="11100000011111000001000001111111" cont="0"/>
        <request index="12" response="00000000011111000000000001111111" foes="11100000011111000000100001111111" cont="0"/>
        <request index="13" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="14" response="00011111011111000000000001111100" foes="00011111111111000000000001111100" cont="0"/>
        <request index="15" response="00011100000000110000000001100000" foes="00011100000000110000000001100000" cont="0"/>
        <request index="16" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="17" response="00000000000000000000000000000000" foes="00011100000000001000000001100000" cont="0"/>
        <request index="18" response="00000000000000000000000000000000" foes="01111100000000000111111111100000" cont="0"/>
        <request index="19" response="00000000000100000000000000000000" foes="01111100000100000111111111100000" cont="0"/>
        <request index="20" response="00000000000000000000000000000000" foes="01111100000010000111111111100000" cont="0"/>
        <request index="21" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="22" response="00000000000000000000000000011111" foes="11111100000000000111110000011111" cont="1"/>
        <request index="23" response="00000011000000000110000000011100" foes="00000011000000000110000000011100" cont="1"/>
        <request index="24" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="25" response="00000000000000000000000000011100" foes="00000000100000000110000000011100" cont="0"/>
        <request index="26" response="00000000011111110000000001111100" foes="00000000011111111110000001111100" cont="0"/>
        <request index="27" response="00010000011111110000000001111100" foes="00010000011111111110000001111100" cont="0"/>
        <request index="28" response="00000000011111110000000001111100" foes="00001000011111111110000001111100" cont="0"/>
        <request index="29" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="30" response="00000000011111000001111101111100" foes="00000000011111000001111111111100" cont="0"/>
        <request index="31" response="00000000011000000001110000000011" foes="00000000011000000001110000000011" cont="0"/>
    </junction>
    <junction id="N0" type="dead_end" x="0.00" y="371.00" incLanes="out_n0_0 out_n0_1" intLanes="" shape="0.00,371.00 7.00,371.00 0.00,371.00" fringe="outer"/>
    <junction id="N1" type="dead_end" x="100.00" y="371.00" incLanes="out_n1_0 out_n1_1" intLanes="" shape="100.00,371.00 107.00,371.00 100.00,371.00" fringe="outer"/>
    <junction id="N2" type="dead_end" x="200.00" y="371.00" incLanes="out_n2_0 out_n2_1" intLanes="" shape="200.00,371.00 207.00,371.00 200.00,371.00" fringe="outer"/>
    <junction id="N3" type="dead_end" x="300.00" y="371.00" incLanes="out_n3_0 out_n3_1" intLanes="" shape="300.00,371.00 307.00,371.00 300.00,371.00" fringe="outer"/>
    <junction id="S0" type="dead_end" x="0.00" y="-71.00" incLanes="out_s0_0 out_s0_1" intLanes="" shape="0.00,-71.00 -7.00,-71.00 0.00,-71.00" fringe="outer"/>
    <junction id="S1" type="dead_end" x="100.00" y="-71.00" incLanes="out_s1_0 out_s1_1" intLanes="" shape="100.00,-71.00 93.00,-71.00 100.00,-71.00" fringe="outer"/>
    <junction id="S2" type="dead_end" x="200.00" y="-71.00" incLanes="out_s2_0 out_s2_1" intLanes="" shape="200.00,-71.00 193.00,-71.00 200.00,-71.00" fringe="outer"/>
    <junction id="S3" type="dead_end" x="300.00" y="-71.00" incLanes="out_s3_0 out_s3_1" intLanes="" shape="300.00,-71.00 293.00,-71.00 300.00,-71.00" fringe="outer"/>
    <junction id="W0" type="dead_end" x="-71.00" y="0.00" incLanes="out_w0_0 out_w0_1" intLanes="" shape="-71.00,0.00 -71.00,7.00 -71.00,0.00" fringe="outer"/>
    <junction id="W1" type="dead_end" x="-71.00" y="100.00" incLanes="out_w1_0 out_w1_1" intLanes="" shape="-71.00,100.00 -71.00,107.00 -71.00,100.00" fringe="outer"/>
    <junction id="W2" type="dead_end" x="-71.00" y="200.00" incLanes="out_w2_0 out_w2_1" intLanes="" shape="-71.00,200.00 -71.00,207.00 -71.00,200.00" fringe="outer"/>
    <junction id="W3" type="dead_end" x="-71.00" y="300.00" incLanes="out_w3_0 out_w3_1" intLanes="" shape="-71.00,300.00 -71.00,307.00 -71.00,300.00" fringe="outer"/>

    <junction id=":J00_32_0" type="internal" x="0.00" y="4.36" incLanes=":J00_5_0 in_s0_0 in_s0_1" intLanes=":J00_10_0 :J00_10_1 :J00_10_2 :J00_13_0 :J00_13_1 :J00_15_0 :J00_16_0 :J00_16_1 :J00_18_0 :J00_18_1 :J00_18_2 :J00_26_0 :J00_26_1 :J00_26_2 :J00_29_0 :J00_29_1"/>
    <junction id=":J00_33_0" type="internal" x="-0.95" y="5.42" incLanes=":J00_5_1 in_s0_0 in_s0_1" intLanes=":J00_10_0 :J00_10_1 :J00_10_2 :J00_13_0 :J00_13_1 :J00_15_0 :J00_16_0 :J00_16_1 :J00_18_0 :J00_18_1 :J00_18_2 :J00_26_0 :J00_26_1 :J00_26_2 :J00_29_0 :J00_29_1"/>
    <junction id=":J00_34_0" type="internal" x="-0.88" y="9.69" incLanes=":J00_7_0 J10_J00_0 in_s0_0 in_s0_1 in_w0_1" intLanes=":J00_8_0 :J00_8_1 :J00_18_0 :J00_18_1 :J00_18_2 :J00_29_0 :J00_29_1"/>
    <junction id=":J00_35_0" type="internal" x="-0.00" y="-4.36" incLanes=":J00_21_0 J01_J00_0 J01_J00_1" intLanes=":J00_0_0 :J00_0_1 :J00_2_0 :J00_2_1 :J00_2_2 :J00_10_0 :J00_10_1 :J00_10_2 :J00_13_0 :J00_13_1 :J00_26_0 :J00_26_1 :J00_26_2 :J00_29_0 :J00_29_1 :J00_31_0"/>
    <junction id=":J00_36_0" type="internal" x="0.95" y="-5.42" incLanes=":J00_21_1 J01_J00_0 J01_J00_1" intLanes=":J00_0_0 :J00_0_1 :J00_2_0 :J00_2_1 :J00_2_2 :J00_10_0 :J00_10_1 :J00_10_2 :J00_13_0 :J00_13_1 :J00_26_0 :J00_26_1 :J00_26_2 :J00_29_0 :J00_29_1 :J00_31_0"/>
    <junction id=":J00_37_0" type="internal" x="0.87" y="-9.69" incLanes=":J00_23_0 J01_J00_0 J01_J00_1 J10_J00_1 in_w0_0" intLanes=":J00_2_0 :J00_2_1 :J00_2_2 :J00_13_0 :J00_13_1 :J00_24_0 :J00_24_1"/>
    <junction id=":J01_32_0" type="internal" x="-0.00" y="104.36" incLanes=":J01_5_0 J00_J01_0 J00_J01_1" intLanes=":J01_10_0 :J01_10_1 :J01_10_2 :J01_13_0 :J01_13_1 :J01_15_0 :J01_16_0 :J01_16_1 :J01_18_0 :J01_18_1 :J01_18_2 :J01_26_0 :J01_26_1 :J01_26_2 :J01_29_0 :J01_29_1"/>
    <junction id=":J01_33_0" type="internal" x="-0.95" y="105.42" incLanes=":J01_5_1 J00_J01_0 J00_J01_1" intLanes=":J01_10_0 :J01_10_1 :J01_10_2 :J01_13_0 :J01_13_1 :J01_15_0 :J01_16_0 :J01_16_1 :J01_18_0 :J01_18_1 :J01_18_2 :J01_26_0 :J01_26_1 :J01_26_2 :J01_29_0 :J01_29_1"/>
    <junction id=":J01_34_0" type="internal" x="-0.88" y="109.69" incLanes=":J01_7_0 J00_J01_0 J00_J01_1 J11_J01_0 in_w1_1" intLanes=":J01_8_0 :J01_8_1 :J01_18_0 :J01_18_1 :J01_18_2 :J01_29_0 :J01_29_1"/>
    <junction id=":J01_35_0" type="internal" x="0.00" y="95.64" incLanes=":J01_21_0 J02_J01_0 J02_J01_1" intLanes=":J01_0_0 :J01_0_1 :J01_2_0 :J01_2_1 :J01_2_2 :J01_10_0 :J01_10_1 :J01_10_2 :J01_13_0 :J01_13_1 :J01_26_0 :J01_26_1 :J01_26_2 :J01_29_0 :J01_29_1 :J01_31_0"/>
    <junction id=":J01_36_0" type="internal" x="0.95" y="94.58" incLanes=":J01_21_1 J02_J01_0 J02_J01_1" intLanes=":J01_0_0 :J01_0_1 :J01_2_0 :J01_2_1 :J01_2_2 :J01_10_0 :J01_10_1 :J01_10_2 :J01_13_0 :J01_13_1 :J01_26_0 :J01_26_1 :J01_26_2 :J01_29_0 :J01_29_1 :J01_31_0"/>
    <junction id=":J01_37_0" type="internal" x="0.88" y="90.31" incLanes=":J01_23_0 J02_J01_0 J02_J01_1 J11_J01_1 in_w1_0" intLanes=":J01_2_0 :J01_2_1 :J01_2_2 :J01_13_0 :J01_13_1 :J01_24_0 :J01_24_1"/>
    <junction id=":J02_32_0" type="internal" x="-0.00" y="204.36" incLanes=":J02_5_0 J01_J02_0 J01_J02_1" intLanes=":J02_10_0 :J02_10_1 :J02_10_2 :J02_13_0 :J02_13_1 :J02_15_0 :J02_16_0 :J02_16_1 :J02_18_0 :J02_18_1 :J02_18_2 :J02_26_0 :J02_26_1 :J02_26_2 :J02_29_0 :J02_29_1"/>
    <junction id=":J02_33_0" type="internal" x="-0.95" y="205.42" incLanes=":J02_5_1 J01_J02_0 J01_J02_1" intLanes=":J02_10_0 :J02_10_1 :J02_10_2 :J02_13_0 :J02_13_1 :J02_15_0 :J02_16_0 :J02_16_1 :J02_18_0 :J02_18_1 :J02_18_2 :J02_26_0 :J02_26_1 :J02_26_2 :J02_29_0 :J02_29_1"/>
    <junction id=":J02_34_0" type="internal" x="-0.88" y="209.69" incLanes=":J02_7_0 J01_J02_0 J01_J02_1 J12_J02_0 in_w2_1" intLanes=":J02_8_0 :J02_8_1 :J02_18_0 :J02_18_1 :J02_18_2 :J02_29_0 :J02_29_1"/>
    <junction id=":J02_35_0" type="internal" x="0.00" y="195.64" incLanes=":J02_21_0 J03_J02_0 J03_J02_1" intLanes=":J02_0_0 :J02_0_1 :J02_2_0 :J02_2_1 :J02_2_2 :J02_10_0 :J02_10_1 :J02_10_2 :J02_13_0 :J02_13_1 :J02_26_0 :J02_26_1 :J02_26_2 :J02_29_0 :J02_29_1 :J02_31_0"/>
    <junction id=":J02_36_0" type="internal" x="0.95" y="194.58" incLanes=":J02_21_1 J03_J02_0 J03_J02_1" intLanes=":J02_0_0 :J02_0_1 :J02_2_0 :J02_2_1 :J02_2_2 :J02_10_0 :J02_10_1 :J02_10_2 :J02_13_0 :J02_13_1 :J02_26_0 :J02_26_1 :J02_26_2 :J02_29_0 :J02_29_1 :J02_31_0"/>
    <junction id=":J02_37_0" type="internal" x="0.88" y="190.31" incLanes=":J02_23_0 J03_J02_0 J03_J02_1 J12_J02_1 in_w2_0" intLanes=":J02_2_0 :J02_2_1 :J02_2_2 :J02_13_0 :J02_13_1 :J02_24_0 :J02_24_1"/>
    <junction id=":J03_32_0" type="internal" x="0.00" y="304.36" incLanes=":J03_5_0 J02_J03_0 J02_J03_1" intLanes=":J03_10_0 :J03_10_1 :J03_10_2 :J03_13_0 :J03_13_1 :J03_15_0 :J03_16_0 :J03_16_1 :J03_18_0 :J03_18_1 :J03_18_2 :J03_26_0 :J03_26_1 :J03_26_2 :J03_29_0 :J03_29_1"/>
    <junction id=":J03_33_0" type="internal" x="-0.95" y="305.42" incLanes=":J03_5_1 J02_J03_0 J02_J03_1" intLanes=":J03_10_0 :J03_10_1 :J03_10_2 :J03_13_0 :J03_13_1 :J03_15_0 :J03_16_0 :J03_16_1 :J03_18_0 :J03_18_1 :J03_18_2 :J03_26_0 :J03_26_1 :J03_26_2 :J03_29_0 :J03_29_1"/>
    <junction id=":J03_34_0" type="internal" x="-0.87" y="309.69" incLanes=":J03_7_0 J02_J03_0 J02_J03_1 J13_J03_0 in_w3_1" intLanes=":J03_8_0 :J03_8_1 :J03_18_0 :J03_18_1 :J03_18_2 :J03_29_0 :J03_29_1"/>
    <junction id=":J03_35_0" type="internal" x="-0.00" y="295.64" incLanes=":J03_21_0 in_n0_0 in_n0_1" intLanes=":J03_0_0 :J03_0_1 :J03_2_0 :J03_2_1 :J03_2_2 :J03_10_0 :J03_10_1 :J03_10_2 :J03_13_0 :J03_13_1 :J03_26_0 :J03_26_1 :J03_26_2 :J03_29_0 :J03_29_1 :J03_31_0"/>
    <junction id=":J03_36_0" type="internal" x="0.95" y="294.58" incLanes=":J03_21_1 in_n0_0 in_n0_1" intLanes=":J03_0_0 :J03_0_1 :J03_2_0 :J03_2_1 :J03_2_2 :J03_10_0 :J03_10_1 :J03_10_2 :J03_13_0 :J03_13_1 :J03_26_0 :J03_26_1 :J03_26_2 :J03_29_0 :J03_29_1 :J03_31_0"/>
    <junction id=":J03_37_0" type="internal" x="0.88" y="290.31" incLanes=":J03_23_0 J13_J03_1 in_n0_0 in_n0_1 in_w3_0" intLanes=":J03_2_0 :J03_2_1 :J03_2_2 :J03_13_0 :J03_13_1 :J03_24_0 :J03_24_1"/>
    <junction id=":J10_32_0" type="internal" x="100.00" y="4.36" incLanes=":J10_5_0 in_s1_0 in_s1_1" intLanes=":J10_10_0 :J10_10_1 :J10_10_2 :J10_13_0 :J10_13_1 :J10_15_0 :J10_16_0 :J10_16_1 :J10_18_0 :J10_18_1 :J10_18_2 :J10_26_0 :J10_26_1 :J10_26_2 :J10_29_0 :J10_29_1"/>
    <junction id=":J10_33_0" type="internal" x="99.05" y="5.42" incLanes=":J10_5_1 in_s1_0 in_s1_1" intLanes=":J10_10_0 :J10_10_1 :J10_10_2 :J10_13_0 :J10_13_1 :J10_15_0 :J10_16_0 :J10_16_1 :J10_18_0 :J10_18_1 :J10_18_2 :J10_26_0 :J10_26_1 :J10_26_2 :J10_29_0 :J10_29_1"/>
    <junction id=":J10_34_0" type="internal" x="99.12" y="9.69" incLanes=":J10_7_0 J00_J10_1 J20_J10_0 in_s1_0 in_s1_1" intLanes=":J10_8_0 :J10_8_1 :J10_18_0 :J10_18_1 :J10_18_2 :J10_29_0 :J10_29_1"/>
    <junction id=":J10_35_0" type="internal" x="100.00" y="-4.36" incLanes=":J10_21_0 J11_J10_0 J11_J10_1" intLanes=":J10_0_0 :J10_0_1 :J10_2_0 :J10_2_1 :J10_2_2 :J10_10_0 :J10_10_1 :J10_10_2 :J10_13_0 :J10_13_1 :J10_26_0 :J10_26_1 :J10_26_2 :J10_29_0 :J10_29_1 :J10_31_0"/>
    <junction id=":J10_36_0" type="internal" x="100.95" y="-5.42" incLanes=":J10_21_1 J11_J10_0 J11_J10_1" intLanes=":J10_0_0 :J10_0_1 :J10_2_0 :J10_2_1 :J10_2_2 :J10_10_0 :J10_10_1 :J10_10_2 :J10_13_0 :J10_13_1 :J10_26_0 :J10_26_1 :J10_26_2 :J10_29_0 :J10_29_1 :J10_31_0"/>
    <junction id=":J10_37_0" type="internal" x="100.88" y="-9.69" incLanes=":J10_23_0 J00_J10_0 J11_J10_0 J11_J10_1 J20_J10_1" intLanes=":J10_2_0 :J10_2_1 :J10_2_2 :J10_13_0 :J10_13_1 :J10_24_0 :J10_24_1"/>
    <junction id=":J11_32_0" type="internal" x="100.00" y="104.36" incLanes=":J11_5_0 J10_J11_0 J10_J11_1" intLanes=":J11_10_0 :J11_10_1 :J11_10_2 :J11_13_0 :J11_13_1 :J11_15_0 :J11_16_0 :J11_16_1 :J11_18_0 :J11_18_1 :J11_18_2 :J11_26_0 :J11_26_1 :J11_26_2 :J11_29_0 :J11_29_1"/>
    <junction id=":J11_33_0" type="internal" x="99.05" y="105.42" incLanes=":J11_5_1 J10_J11_0 J10_J11_1" intLanes=":J11_10_0 :J11_10_1 :J11_10_2 :J11_13_0 :J11_13_1 :J11_15_0 :J11_16_0 :J11_16_1 :J11_18_0 :J11_18_1 :J11_18_2 :J11_26_0 :J11_26_1 :J11_26_2 :J11_29_0 :J11_29_1"/>
    <junction id=":J11_34_0" type="internal" x="99.12" y="109.69" incLanes=":J11_7_0 J01_J11_1 J10_J11_0 J10_J11_1 J21_J11_0" intLanes=":J11_8_0 :J11_8_1 :J11_18_0 :J11_18_1 :J11_18_2 :J11_29_0 :J11_29_1"/>
    <junction id=":J11_35_0" type="internal" x="100.00" y="95.64" incLanes=":J11_21_0 J12_J11_0 J12_J11_1" intLanes=":J11_0_0 :J11_0_1 :J11_2_0 :J11_2_1 :J11_2_2 :J11_10_0 :J11_10_1 :J11_10_2 :J11_13_0 :J11_13_1 :J11_26_0 :J11_26_1 :J11_26_2 :J11_29_0 :J11_29_1 :J11_31_0"/>
    <junction id=":J11_36_0" type="internal" x="100.95" y="94.58" incLanes=":J11_21_1 J12_J11_0 J12_J11_1" intLanes=":J11_0_0 :J11_0_1 :J11_2_0 :J11_2_1 :J11_2_2 :J11_10_0 :J11_10_1 :J11_10_2 :J11_13_0 :J11_13_1 :J11_26_0 :J11_26_1 :J11_26_2 :J11_29_0 :J11_29_1 :J11_31_0"/>
    <junction id=":J11_37_0" type="internal" x="100.88" y="90.31" incLanes=":J11_23_0 J01_J11_0 J12_J11_0 J12_J11_1 J21_J11_1" intLanes=":J11_2_0 :J11_2_1 :J11_2_2 :J11_13_0 :J11_13_1 :J11_24_0 :J11_24_1"/>
    <junction id=":J12_32_0" type="internal" x="100.00" y="204.36" incLanes=":J12_5_0 J11_J12_0 J11_J12_1" intLanes=":J12_10_0 :J12_10_1 :J12_10_2 :J12_13_0 :J12_13_1 :J12_15_0 :J12_16_0 :J12_16_1 :J12_18_0 :J12_18_1 :J12_18_2 :J12_26_0 :J12_26_1 :J12_26_2 :J12_29_0 :J12_29_1"/>
    <junction id=":J12_33_0" type="internal" x="99.05" y="205.42" incLanes=":J12_5_1 J11_J12_0 J11_J12_1" intLanes=":J12_10_0 :J12_10_1 :J12_10_2 :J12_13_0 :J12_13_1 :J12_15_0 :J12_16_0 :J12_16_1 :J12_18_0 :J12_18_1 :J12_18_2 :J12_26_0 :J12_26_1 :J12_26_2 :J12_29_0 :J12_29_1"/>
    <junction id=":J12_34_0" type="internal" x="99.12" y="209.69" incLanes=":J12_7_0 J02_J12_1 J11_J12_0 J11_J12_1 J22_J12_0" intLanes=":J12_8_0 :J12_8_1 :J12_18_0 :J12_18_1 :J12_18_2 :J12_29_0 :J12_29_1"/>
    <junction id=":J12_35_0" type="internal" x="100.00" y="195.64" incLanes=":J12_21_0 J13_J12_0 J13_J12_1" intLanes=":J12_0_0 :J12_0_1 :J12_2_0 :J12_2_1 :J12_2_2 :J12_10_0 :J12_10_1 :J12_10_2 :J12_13_0 :J12_13_1 :J12_26_0 :J12_26_1 :J12_26_2 :J12_29_0 :J12_29_1 :J12_31_0"/>
    <junction id=":J12_36_0" type="internal" x="100.95" y="194.58" incLanes=":J12_21_1 J13_J12_0 J13_J12_1" intLanes=":J12_0_0 :J12_0_1 :J12_2_0 :J12_2_1 :J12_2_2 :J12_10_0 :J12_10_1 :J12_10_2 :J12_13_0 :J12_13_1 :J12_26_0 :J12_26_1 :J12_26_2 :J12_29_0 :J12_29_1 :J12_31_0"/>
    <junction id=":J12_37_0" type="internal" x="100.88" y="190.31" incLanes=":J12_23_0 J02_J12_0 J13_J12_0 J13_J12_1 J22_J12_1" intLanes=":J12_2_0 :J12_2_1 :J12_2_2 :J12_13_0 :J12_13_1 :J12_24_0 :J12_24_1"/>
    <junction id=":J13_32_0" type="internal" x="100.00" y="304.36" incLanes=":J13_5_0 J12_J13_0 J12_J13_1" intLanes=":J13_10_0 :J13_10_1 :J13_10_2 :J13_13_0 :J13_13_1 :J13_15_0 :J13_16_0 :J13_16_1 :J13_18_0 :J13_18_1 :J13_18_2 :J13_26_0 :J13_26_1 :J13_26_2 :J13_29_0 :J13_29_1"/>
    <junction id=":J13_33_0" type="internal" x="99.05" y="305.42" incLanes=":J13_5_1 J12_J13_0 J12_J13_1" intLanes=":J13_10_0 :J13_10_1 :J13_10_2 :J13_13_0 :J13_13_1 :J13_15_0 :J13_16_0 :J13_16_1 :J13_18_0 :J13_18_1 :J13_18_2 :J13_26_0 :J13_26_1 :J13_26_2 :J13_29_0 :J13_29_1"/>
    <junction id=":J13_34_0" type="internal" x="99.12" y="309.69" incLanes=":J13_7_0 J03_J13_1 J12_J13_0 J12_J13_1 J23_J13_0" intLanes=":J13_8_0 :J13_8_1 :J13_18_0 :J13_18_1 :J13_18_2 :J13_29_0 :J13_29_1"/>
    <junction id=":J13_35_0" type="internal" x="100.00" y="295.64" incLanes=":J13_21_0 in_n1_0 in_n1_1" intLanes=":J13_0_0 :J13_0_1 :J13_2_0 :J13_2_1 :J13_2_2 :J13_10_0 :J13_10_1 :J13_10_2 :J13_13_0 :J13_13_1 :J13_26_0 :J13_26_1 :J13_26_2 :J13_29_0 :J13_29_1 :J13_31_0"/>
    <junction id=":J13_36_0" type="internal" x="100.95" y="294.58" incLanes=":J13_21_1 in_n1_0 in_n1_1" intLanes=":J13_0_0 :J13_0_1 :J13_2_0 :J13_2_1 :J13_2_2 :J13_10_0 :J13_10_1 :J13_10_2 :J13_13_0 :J13_13_1 :J13_26_0 :J13_26_1 :J13_26_2 :J13_29_0 :J13_29_1 :J13_31_0"/>
    <junction id=":J13_37_0" type="internal" x="100.88" y="290.31" incLanes=":J13_23_0 J03_J13_0 J23_J13_1 in_n1_0 in_n1_1" intLanes=":J13_2_0 :J13_2_1 :J13_2_2 :J13_13_0 :J13_13_1 :J13_24_0 :J13_24_1"/>
    <junction id=":J20_32_0" type="internal" x="200.00" y="4.36" incLanes=":J20_5_0 in_s2_0 in_s2_1" intLanes=":J20_10_0 :J20_10_1 :J20_10_2 :J20_13_0 :J20_13_1 :J20_15_0 :J20_16_0 :J20_16_1 :J20_18_0 :J20_18_1 :J20_18_2 :J20_26_0 :J20_26_1 :J20_26_2 :J20_29_0 :J20_29_1"/>
    <junction id=":J20_33_0" type="internal" x="199.05" y="5.42" incLanes=":J20_5_1 in_s2_0 in_s2_1" intLanes=":J20_10_0 :J20_10_1 :J20_10_2 :J20_13_0 :J20_13_1 :J20_15_0 :J20_16_0 :J20_16_1 :J20_18_0 :J20_18_1 :J20_18_2 :J20_26_0 :J20_26_1 :J20_26_2 :J20_29_0 :J20_29_1"/>
    <junction id=":J20_34_0" type="internal" x="199.12" y="9.69" incLanes=":J20_7_0 J10_J20_1 J30_J20_0 in_s2_0 in_s2_1" intLanes=":J20_8_0 :J20_8_1 :J20_18_0 :J20_18_1 :J20_18_2 :J20_29_0 :J20_29_1"/>
    <junction id=":J20_35_0" type="internal" x="200.00" y="-4.36" incLanes=":J20_21_0 J21_J20_0 J21_J20_1" intLanes=":J20_0_0 :J20_0_1 :J20_2_0 :J20_2_1 :J20_2_2 :J20_10_0 :J20_10_1 :J20_10_2 :J20_13_0 :J20_13_1 :J20_26_0 :J20_26_1 :J20_26_2 :J20_29_0 :J20_29_1 :J20_31_0"/>
    <junction id=":J20_36_0" type="internal" x="200.95" y="-5.42" incLanes=":J20_21_1 J21_J20_0 J21_J20_1" intLanes=":J20_0_0 :J20_0_1 :J20_2_0 :J20_2_1 :J20_2_2 :J20_10_0 :J20_10_1 :J20_10_2 :J20_13_0 :J20_13_1 :J20_26_0 :J20_26_1 :J20_26_2 :J20_29_0 :J20_29_1 :J20_31_0"/>
    <junction id=":J20_37_0" type="internal" x="200.88" y="-9.69" incLanes=":J20_23_0 J10_J20_0 J21_J20_0 J21_J20_1 J30_J20_1" intLanes=":J20_2_0 :J20_2_1 :J20_2_2 :J20_13_0 :J20_13_1 :J20_24_0 :J20_24_1"/>
    <junction id=":J21_32_0" type="internal" x="200.00" y="104.36" incLanes=":J21_5_0 J20_J21_0 J20_J21_1" intLanes=":J21_10_0 :J21_10_1 :J21_10_2 :J21_13_0 :J21_13_1 :J21_15_0 :J21_16_0 :J21_16_1 :J21_18_0 :J21_18_1 :J21_18_2 :J21_26_0 :J21_26_1 :J21_26_2 :J21_29_0 :J21_29_1"/>
    <junction id=":J21_33_0" type="internal" x="199.05" y="105.42" incLanes=":J21_5_1 J20_J21_0 J20_J21_1" intLanes=":J21_10_0 :J21_10_1 :J21_10_2 :J21_13_0 :J21_13_1 :J21_15_0 :J21_16_0 :J21_16_1 :J21_18_0 :J21_18_1 :J21_18_2 :J21_26_0 :J21_26_1 :J21_26_2 :J21_29_0 :J21_29_1"/>
    <junction id=":J21_34_0" type="internal" x="199.12" y="109.69" incLanes=":J21_7_0 J11_J21_1 J20_J21_0 J20_J21_1 J31_J21_0" intLanes=":J21_8_0 :J21_8_1 :J21_18_0 :J21_18_1 :J21_18_2 :J21_29_0 :J21_29_1"/>
    <junction id=":J21_35_0" type="internal" x="200.00" y="95.64" incLanes=":J21_21_0 J22_J21_0 J22_J21_1" intLanes=":J21_0_0 :J21_0_1 :J21_2_0 :J21_2_1 :J21_2_2 :J21_10_0 :J21_10_1 :J21_10_2 :J21_13_0 :J21_13_1 :J21_26_0 :J21_26_1 :J21_26_2 :J21_29_0 :J21_29_1 :J21_31_0"/>
    <junction id=":J21_36_0" type="internal" x="200.95" y="94.58" incLanes=":J21_21_1 J22_J21_0 J22_J21_1" intLanes=":J21_0_0 :J21_0_1 :J21_2_0 :J21_2_1 :J21_2_2 :J21_10_0 :J21_10_1 :J21_10_2 :J21_13_0 :J21_13_1 :J21_26_0 :J21_26_1 :J21_26_2 :J21_29_0 :J21_29_1 :J21_31_0"/>
    <junction id=":J21_37_0" type="internal" x="200.88" y="90.31" incLanes=":J21_23_0 J11_J21_0 J22_J21_0 J22_J21_1 J31_J21_1" intLanes=":J21_2_0 :J21_2_1 :J21_2_2 :J21_13_0 :J21_13_1 :J21_24_0 :J21_24_1"/>
    <junction id=":J22_32_0" type="internal" x="200.00" y="204.36" incLanes=":J22_5_0 J21_J22_0 J21_J22_1" intLanes=":J22_10_0 :J22_10_1 :J22_10_2 :J22_13_0 :J22_13_1 :J22_15_0 :J22_16_0 :J22_16_1 :J22_18_0 :J22_18_1 :J22_18_2 :J22_26_0 :J22_26_1 :J22_26_2 :J22_29_0 :J22_29_1"/>
    <junction id=":J22_33_0" type="internal" x="199.05" y="205.42" incLanes=":J22_5_1 J21_J22_0 J21_J22_1" intLanes=":J22_10_0 :J22_10_1 :J22_10_2 :J22_13_0 :J22_13_1 :J22_15_0 :J22_16_0 :J22_16_1 :J22_18_0 :J22_18_1 :J22_18_2 :J22_26_0 :J22_26_1 :J22_26_2 :J22_29_0 :J22_29_1"/>
    <junction id=":J22_34_0" type="internal" x="199.12" y="209.69" incLanes=":J22_7_0 J12_J22_1 J21_J22_0 J21_J22_1 J32_J22_0" intLanes=":J22_8_0 :J22_8_1 :J22_18_0 :J22_18_1 :J22_18_2 :J22_29_0 :J22_29_1"/>
    <junction id=":J22_35_0" type="internal" x="200.00" y="195.64" incLanes=":J22_21_0 J23_J22_0 J23_J22_1" intLanes=":J22_0_0 :J22_0_1 :J22_2_0 :J22_2_1 :J22_2_2 :J22_10_0 :J22_10_1 :J22_10_2 :J22_13_0 :J22_13_1 :J22_26_0 :J22_26_1 :J22_26_2 :J22_29_0 :J22_29_1 :J22_31_0"/>
    <junction id=":J22_36_0" type="internal" x="200.95" y="194.58" incLanes=":J22_21_1 J23_J22_0 J23_J22_1" intLanes=":J22_0_0 :J22_0_1 :J22_2_0 :J22_2_1 :J22_2_2 :J22_10_0 :J22_10_1 :J22_10_2 :J22_13_0 :J22_13_1 :J22_26_0 :J22_26_1 :J22_26_2 :J22_29_0 :J22_29_1 :J22_31_0"/>
    <junction id=":J22_37_0" type="internal" x="200.88" y="190.31" incLanes=":J22_23_0 J12_J22_0 J23_J22_0 J23_J22_1 J32_J22_1" intLanes=":J22_2_0 :J22_2_1 :J22_2_2 :J22_13_0 :J22_13_1 :J22_24_0 :J22_24_1"/>
    <junction id=":J23_32_0" type="internal" x="200.00" y="304.36" incLanes=":J23_5_0 J22_J23_0 J22_J23_1" intLanes=":J23_10_0 :J23_10_1 :J23_10_2 :J23_13_0 :J23_13_1 :J23_15_0 :J23_16_0 :J23_16_1 :J23_18_0 :J23_18_1 :J23_18_2 :J23_26_0 :J23_26_1 :J23_26_2 :J23_29_0 :J23_29_1"/>
    <junction id=":J23_33_0" type="internal" x="199.05" y="305.42" incLanes=":J23_5_1 J22_J23_0 J22_J23_1" intLanes=":J23_10_0 :J23_10_1 :J23_10_2 :J23_13_0 :J23_13_1 :J23_15_0 :J23_16_0 :J23_16_1 :J23_18_0 :J23_18_1 :J23_18_2 :J23_26_0 :J23_26_1 :J23_26_2 :J23_29_0 :J23_29_1"/>
    <junction id=":J23_34_0" type="internal" x="199.12" y="309.69" incLanes=":J23_7_0 J13_J23_1 J22_J23_0 J22_J23_1 J33_J23_0" intLanes=":J23_8_0 :J23_8_1 :J23_18_0 :J23_18_1 :J23_18_2 :J23_29_0 :J23_29_1"/>
    <junction id=":J23_35_0" type="internal" x="200.00" y="295.64" incLanes=":J23_21_0 in_n2_0 in_n2_1" intLanes=":J23_0_0 :J23_0_1 :J23_2_0 :J23_2_1 :J23_2_2 :J23_10_0 :J23_10_1 :J23_10_2 :J23_13_0 :J23_13_1 :J23_26_0 :J23_26_1 :J23_26_2 :J23_29_0 :J23_29_1 :J23_31_0"/>
    <junction id=":J23_36_0" type="internal" x="200.95" y="294.58" incLanes=":J23_21_1 in_n2_0 in_n2_1" intLanes=":J23_0_0 :J23_0_1 :J23_2_0 :J23_2_1 :J23_2_2 :J23_10_0 :J23_10_1 :J23_10_2 :J23_13_0 :J23_13_1 :J23_26_0 :J23_26_1 :J23_26_2 :J23_29_0 :J23_29_1 :J23_31_0"/>
    <junction id=":J23_37_0" type="internal" x="200.88" y="290.31" incLanes=":J23_23_0 J13_J23_0 J33_J23_1 in_n2_0 in_n2_1" intLanes=":J23_2_0 :J23_2_1 :J23_2_2 :J23_13_0 :J23_13_1 :J23_24_0 :J23_24_1"/>
    <junction id=":J30_32_0" type="internal" x="300.00" y="4.36" incLanes=":J30_5_0 in_s3_0 in_s3_1" intLanes=":J30_10_0 :J30_10_1 :J30_10_2 :J30_13_0 :J30_13_1 :J30_15_0 :J30_16_0 :J30_16_1 :J30_18_0 :J30_18_1 :J30_18_2 :J30_26_0 :J30_26_1 :J30_26_2 :J30_29_0 :J30_29_1"/>
    <junction id=":J30_33_0" type="internal" x="299.05" y="5.42" incLanes=":J30_5_1 in_s3_0 in_s3_1" intLanes=":J30_10_0 :J30_10_1 :J30_10_2 :J30_13_0 :J30_13_1 :J30_15_0 :J30_16_0 :J30_16_1 :J30_18_0 :J30_18_1 :J30_18_2 :J30_26_0 :J30_26_1 :J30_26_2 :J30_29_0 :J30_29_1"/>
    <junction id=":J30_34_0" type="internal" x="299.12" y="9.69" incLanes=":J30_7_0 J20_J30_1 in_e0_0 in_s3_0 in_s3_1" intLanes=":J30_8_0 :J30_8_1 :J30_18_0 :J30_18_1 :J30_18_2 :J30_29_0 :J30_29_1"/>
    <junction id=":J30_35_0" type="internal" x="300.00" y="-4.36" incLanes=":J30_21_0 J31_J30_0 J31_J30_1" intLanes=":J30_0_0 :J30_0_1 :J30_2_0 :J30_2_1 :J30_2_2 :J30_10_0 :J30_10_1 :J30_10_2 :J30_13_0 :J30_13_1 :J30_26_0 :J30_26_1 :J30_26_2 :J30_29_0 :J30_29_1 :J30_31_0"/>
    <junction id=":J30_36_0" type="internal" x="300.95" y="-5.42" incLanes=":J30_21_1 J31_J30_0 J31_J30_1" intLanes=":J30_0_0 :J30_0_1 :J30_2_0 :J30_2_1 :J30_2_2 :J30_10_0 :J30_10_1 :J30_10_2 :J30_13_0 :J30_13_1 :J30_26_0 :J30_26_1 :J30_26_2 :J30_29_0 :J30_29_1 :J30_31_0"/>
    <junction id=":J30_37_0" type="internal" x="300.88" y="-9.69" incLanes=":J30_23_0 J20_J30_0 J31_J30_0 J31_J30_1 in_e0_1" intLanes=":J30_2_0 :J30_2_1 :J30_2_2 :J30_13_0 :J30_13_1 :J30_24_0 :J30_24_1"/>
    <junction id=":J31_32_0" type="internal" x="300.00" y="104.36" incLanes=":J31_5_0 J30_J31_0 J30_J31_1" intLanes=":J31_10_0 :J31_10_1 :J31_10_2 :J31_13_0 :J31_13_1 :J31_15_0 :J31_16_0 :J31_16_1 :J31_18_0 :J31_18_1 :J31_18_2 :J31_26_0 :J31_26_1 :J31_26_2 :J31_29_0 :J31_29_1"/>
    <junction id=":J31_33_0" type="internal" x="299.05" y="105.42" incLanes=":J31_5_1 J30_J31_0 J30_J31_1" intLanes=":J31_10_0 :J31_10_1 :J31_10_2 :J31_13_0 :J31_13_1 :J31_15_0 :J31_16_0 :J31_16_1 :J31_18_0 :J31_18_1 :J31_18_2 :J31_26_0 :J31_26_1 :J31_26_2 :J31_29_0 :J31_29_1"/>
    <junction id=":J31_34_0" type="internal" x="299.12" y="109.69" incLanes=":J31_7_0 J21_J31_1 J30_J31_0 J30_J31_1 in_e1_0" intLanes=":J31_8_0 :J31_8_1 :J31_18_0 :J31_18_1 :J31_18_2 :J31_29_0 :J31_29_1"/>
    <junction id=":J31_35_0" type="internal" x="300.00" y="95.64" incLanes=":J31_21_0 J32_J31_0 J32_J31_1" intLanes=":J31_0_0 :J31_0_1 :J31_2_0 :J31_2_1 :J31_2_2 :J31_10_0 :J31_10_1 :J31_10_2 :J31_13_0 :J31_13_1 :J31_26_0 :J31_26_1 :J31_26_2 :J31_29_0 :J31_29_1 :J31_31_0"/>
    <junction id=":J31_36_0" type="internal" x="300.95" y="94.58" incLanes=":J31_21_1 J32_J31_0 J32_J31_1" intLanes=":J31_0_0 :J31_0_1 :J31_2_0 :J31_2_1 :J31_2_2 :J31_10_0 :J31_10_1 :J31_10_2 :J31_13_0 :J31_13_1 :J31_26_0 :J31_26_1 :J31_26_2 :J31_29_0 :J31_29_1 :J31_31_0"/>
    <junction id=":J31_37_0" type="internal" x="300.88" y="90.31" incLanes=":J31_23_0 J21_J31_0 J32_J31_0 J32_J31_1 in_e1_1" intLanes=":J31_2_0 :J31_2_1 :J31_2_2 :J31_13_0 :J31_13_1 :J31_24_0 :J31_24_1"/>
    <junction id=":J32_32_0" type="internal" x="300.00" y="204.36" incLanes=":J32_5_0 J31_J32_0 J31_J32_1" intLanes=":J32_10_0 :J32_10_1 :J32_10_2 :J32_13_0 :J32_13_1 :J32_15_0 :J32_16_0 :J32_16_1 :J32_18_0 :J32_18_1 :J32_18_2 :J32_26_0 :J32_26_1 :J32_26_2 :J32_29_0 :J32_29_1"/>
    <junction id=":J32_33_0" type="internal" x="299.05" y="205.42" incLanes=":J32_5_1 J31_J32_0 J31_J32_1" intLanes=":J32_10_0 :J32_10_1 :J32_10_2 :J32_13_0 :J32_13_1 :J32_15_0 :J32_16_0 :J32_16_1 :J32_18_0 :J32_18_1 :J32_18_2 :J32_26_0 :J32_26_1 :J32_26_2 :J32_29_0 :J32_29_1"/>
    <junction id=":J32_34_0" type="internal" x="299.12" y="209.69" incLanes=":J32_7_0 J22_J32_1 J31_J32_0 J31_J32_1 in_e2_0" intLanes=":J32_8_0 :J32_8_1 :J32_18_0 :J32_18_1 :J32_18_2 :J32_29_0 :J32_29_1"/>
    <junction id=":J32_35_0" type="internal" x="300.00" y="195.64" incLanes=":J32_21_0 J33_J32_0 J33_J32_1" intLanes=":J32_0_0 :J32_0_1 :J32_2_0 :J32_2_1 :J32_2_2 :J32_10_0 :J32_10_1 :J32_10_2 :J32_13_0 :J32_13_1 :J32_26_0 :J32_26_1 :J32_26_2 :J32_29_0 :J32_29_1 :J32_31_0"/>
    <junction id=":J32_36_0" type="internal" x="300.95" y="194.58" incLanes=":J32_21_1 J33_J32_0 J33_J32_1" intLanes=":J32_0_0 :J32_0_1 :J32_2_0 :J32_2_1 :J32_2_2 :J32_10_0 :J32_10_1 :J32_10_2 :J32_13_0 :J32_13_1 :J32_26_0 :J32_26_1 :J32_26_2 :J32_29_0 :J32_29_1 :J32_31_0"/>
    <junction id=":J32_37_0" type="internal" x="300.88" y="190.31" incLanes=":J32_23_0 J22_J32_0 J33_J32_0 J33_J32_1 in_e2_1" intLanes=":J32_2_0 :J32_2_1 :J32_2_2 :J32_13_0 :J32_13_1 :J32_24_0 :J32_24_1"/>
    <junction id=":J33_32_0" type="internal" x="300.00" y="304.36" incLanes=":J33_5_0 J32_J33_0 J32_J33_1" intLanes=":J33_10_0 :J33_10_1 :J33_10_2 :J33_13_0 :J33_13_1 :J33_15_0 :J33_16_0 :J33_16_1 :J33_18_0 :J33_18_1 :J33_18_2 :J33_26_0 :J33_26_1 :J33_26_2 :J33_29_0 :J33_29_1"/>
    <junction id=":J33_33_0" type="internal" x="299.05" y="305.42" incLanes=":J33_5_1 J32_J33_0 J32_J33_1" intLanes=":J33_10_0 :J33_10_1 :J33_10_2 :J33_13_0 :J33_13_1 :J33_15_0 :J33_16_0 :J33_16_1 :J33_18_0 :J33_18_1 :J33_18_2 :J33_26_0 :J33_26_1 :J33_26_2 :J33_29_0 :J33_29_1"/>
    <junction id=":J33_34_0" type="internal" x="299.12" y="309.69" incLanes=":J33_7_0 J23_J33_1 J32_J33_0 J32_J33_1 in_e3_0" intLanes=":J33_8_0 :J33_8_1 :J33_18_0 :J33_18_1 :J33_18_2 :J33_29_0 :J33_29_1"/>
    <junction id=":J33_35_0" type="internal" x="300.00" y="295.64" incLanes=":J33_21_0 in_n3_0 in_n3_1" intLanes=":J33_0_0 :J33_0_1 :J33_2_0 :J33_2_1 :J33_2_2 :J33_10_0 :J33_10_1 :J33_10_2 :J33_13_0 :J33_13_1 :J33_26_0 :J33_26_1 :J33_26_2 :J33_29_0 :J33_29_1 :J33_31_0"/>
    <junction id=":J33_36_0" type="internal" x="300.95" y="294.58" incLanes=":J33_21_1 in_n3_0 in_n3_1" intLanes=":J33_0_0 :J33_0_1 :J33_2_0 :J33_2_1 :J33_2_2 :J33_10_0 :J33_10_1 :J33_10_2 :J33_13_0 :J33_13_1 :J33_26_0 :J33_26_1 :J33_26_2 :J33_29_0 :J33_29_1 :J33_31_0"/>
    <junction id=":J33_37_0" type="internal" x="300.88" y="290.31" incLanes=":J33_23_0 J23_J33_0 in_e3_1 in_n3_0 in_n3_1" intLanes=":J33_2_0 :J33_2_1 :J33_2_2 :J33_13_0 :J33_13_1 :J33_24_0 :J33_24_1"/>

    <connection from="J00_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_16_0" dir="r" state="M"/>
    <connection from="J00_J01" to="J01_J11" fromLane="0" toLane="1" via=":J01_16_1" dir="r" state="M"/>
    <connection from="J00_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_18_0" dir="s" state="M"/>
    <connection from="J00_J01" to="J01_J02" fromLane="0" toLane="1" via=":J01_18_1" dir="s" state="m"/>
    <connection from="J00_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_18_2" dir="s" state="M"/>
    <connection from="J00_J01" to="out_w1" fromLane="1" toLane="0" via=":J01_21_0" dir="l" state="m"/>
    <connection from="J00_J01" to="out_w1" fromLane="1" toLane="1" via=":J01_21_1" dir="l" state="m"/>
    <connection from="J00_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_23_0" dir="t" state="m"/>
    <connection from="J00_J10" to="out_s1" fromLane="0" toLane="0" via=":J10_24_0" dir="r" state="m"/>
    <connection from="J00_J10" to="out_s1" fromLane="0" toLane="1" via=":J10_24_1" dir="r" state="m"/>
    <connection from="J00_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_26_0" dir="s" state="m"/>
    <connection from="J00_J10" to="J10_J20" fromLane="0" toLane="1" via=":J10_26_1" dir="s" state="m"/>
    <connection from="J00_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_26_2" dir="s" state="m"/>
    <connection from="J00_J10" to="J10_J11" fromLane="1" toLane="0" via=":J10_29_0" dir="l" state="m"/>
    <connection from="J00_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_29_1" dir="l" state="m"/>
    <connection from="J00_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_31_0" dir="t" state="m"/>
    <connection from="J01_J00" to="out_w0" fromLane="0" toLane="0" via=":J00_0_0" dir="r" state="M"/>
    <connection from="J01_J00" to="out_w0" fromLane="0" toLane="1" via=":J00_0_1" dir="r" state="M"/>
    <connection from="J01_J00" to="out_s0" fromLane="0" toLane="0" via=":J00_2_0" dir="s" state="M"/>
    <connection from="J01_J00" to="out_s0" fromLane="0" toLane="1" via=":J00_2_1" dir="s" state="m"/>
    <connection from="J01_J00" to="out_s0" fromLane="1" toLane="1" via=":J00_2_2" dir="s" state="M"/>
    <connection from="J01_J00" to="J00_J10" fromLane="1" toLane="0" via=":J00_5_0" dir="l" state="m"/>
    <connection from="J01_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_5_1" dir="l" state="m"/>
    <connection from="J01_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_7_0" dir="t" state="m"/>
    <connection from="J01_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_16_0" dir="r" state="M"/>
    <connection from="J01_J02" to="J02_J12" fromLane="0" toLane="1" via=":J02_16_1" dir="r" state="M"/>
    <connection from="J01_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_18_0" dir="s" state="M"/>
    <connection from="J01_J02" to="J02_J03" fromLane="0" toLane="1" via=":J02_18_1" dir="s" state="m"/>
    <connection from="J01_J02" to="J02_J03" fromLane="1" toLane="1" via=":J02_18_2" dir="s" state="M"/>
    <connection from="J01_J02" to="out_w2" fromLane="1" toLane="0" via=":J02_21_0" dir="l" state="m"/>
    <connection from="J01_J02" to="out_w2" fromLane="1" toLane="1" via=":J02_21_1" dir="l" state="m"/>
    <connection from="J01_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_23_0" dir="t" state="m"/>
    <connection from="J01_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_24_0" dir="r" state="m"/>
    <connection from="J01_J11" to="J11_J10" fromLane="0" toLane="1" via=":J11_24_1" dir="r" state="m"/>
    <connection from="J01_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_26_0" dir="s" state="m"/>
    <connection from="J01_J11" to="J11_J21" fromLane="0" toLane="1" via=":J11_26_1" dir="s" state="m"/>
    <connection from="J01_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_26_2" dir="s" state="m"/>
    <connection from="J01_J11" to="J11_J12" fromLane="1" toLane="0" via=":J11_29_0" dir="l" state="m"/>
    <connection from="J01_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_29_1" dir="l" state="m"/>
    <connection from="J01_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_31_0" dir="t" state="m"/>
    <connection from="J02_J01" to="out_w1" fromLane="0" toLane="0" via=":J01_0_0" dir="r" state="M"/>
    <connection from="J02_J01" to="out_w1" fromLane="0" toLane="1" via=":J01_0_1" dir="r" state="M"/>
    <connection from="J02_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_2_0" dir="s" state="M"/>
    <connection from="J02_J01" to="J01_J00" fromLane="0" toLane="1" via=":J01_2_1" dir="s" state="m"/>
    <connection from="J02_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_2_2" dir="s" state="M"/>
    <connection from="J02_J01" to="J01_J11" fromLane="1" toLane="0" via=":J01_5_0" dir="l" state="m"/>
    <connection from="J02_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_5_1" dir="l" state="m"/>
    <connection from="J02_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_7_0" dir="t" state="m"/>
    <connection from="J02_J03" to="J03_J13" fromLane="0" toLane="0" via=":J03_16_0" dir="r" state="M"/>
    <connection from="J02_J03" to="J03_J13" fromLane="0" toLane="1" via=":J03_16_1" dir="r" state="M"/>
    <connection from="J02_J03" to="out_n0" fromLane="0" toLane="0" via=":J03_18_0" dir="s" state="M"/>
    <connection from="J02_J03" to="out_n0" fromLane="0" toLane="1" via=":J03_18_1" dir="s" state="m"/>
    <connection from="J02_J03" to="out_n0" fromLane="1" toLane="1" via=":J03_18_2" dir="s" state="M"/>
    <connection from="J02_J03" to="out_w3" fromLane="1" toLane="0" via=":J03_21_0" dir="l" state="m"/>
    <connection from="J02_J03" to="out_w3" fromLane="1" toLane="1" via=":J03_21_1" dir="l" state="m"/>
    <connection from="J02_J03" to="J03_J02" fromLane="1" toLane="1" via=":J03_23_0" dir="t" state="m"/>
    <connection from="J02_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_24_0" dir="r" state="m"/>
    <connection from="J02_J12" to="J12_J11" fromLane="0" toLane="1" via=":J12_24_1" dir="r" state="m"/>
    <connection from="J02_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_26_0" dir="s" state="m"/>
    <connection from="J02_J12" to="J12_J22" fromLane="0" toLane="1" via=":J12_26_1" dir="s" state="m"/>
    <connection from="J02_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_26_2" dir="s" state="m"/>
    <connection from="J02_J12" to="J12_J13" fromLane="1" toLane="0" via=":J12_29_0" dir="l" state="m"/>
    <connection from="J02_J12" to="J12_J13" fromLane="1" toLane="1" via=":J12_29_1" dir="l" state="m"/>
    <connection from="J02_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_31_0" dir="t" state="m"/>
    <connection from="J03_J02" to="out_w2" fromLane="0" toLane="0" via=":J02_0_0" dir="r" state="M"/>
    <connection from="J03_J02" to="out_w2" fromLane="0" toLane="1" via=":J02_0_1" dir="r" state="M"/>
    <connection from="J03_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_2_0" dir="s" state="M"/>
    <connection from="J03_J02" to="J02_J01" fromLane="0" toLane="1" via=":J02_2_1" dir="s" state="m"/>
    <connection from="J03_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_2_2" dir="s" state="M"/>
    <connection from="J03_J02" to="J02_J12" fromLane="1" toLane="0" via=":J02_5_0" dir="l" state="m"/>
    <connection from="J03_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_5_1" dir="l" state="m"/>
    <connection from="J03_J02" to="J02_J03" fromLane="1" toLane="1" via=":J02_7_0" dir="t" state="m"/>
    <connection from="J03_J13" to="J13_J12" fromLane="0" toLane="0" via=":J13_24_0" dir="r" state="m"/>
    <connection from="J03_J13" to="J13_J12" fromLane="0" toLane="1" via=":J13_24_1" dir="r" state="m"/>
    <connection from="J03_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_26_0" dir="s" state="m"/>
    <connection from="J03_J13" to="J13_J23" fromLane="0" toLane="1" via=":J13_26_1" dir="s" state="m"/>
    <connection from="J03_J13" to="J13_J23" fromLane="1" toLane="1" via=":J13_26_2" dir="s" state="m"/>
    <connection from="J03_J13" to="out_n1" fromLane="1" toLane="0" via=":J13_29_0" dir="l" state="m"/>
    <connection from="J03_J13" to="out_n1" fromLane="1" toLane="1" via=":J13_29_1" dir="l" state="m"/>
    <connection from="J03_J13" to="J13_J03" fromLane="1" toLane="1" via=":J13_31_0" dir="t" state="m"/>
    <connection from="J10_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_8_0" dir="r" state="m"/>
    <connection from="J10_J00" to="J00_J01" fromLane="0" toLane="1" via=":J00_8_1" dir="r" state="m"/>
    <connection from="J10_J00" to="out_w0" fromLane="0" toLane="0" via=":J00_10_0" dir="s" state="m"/>
    <connection from="J10_J00" to="out_w0" fromLane="0" toLane="1" via=":J00_10_1" dir="s" state="m"/>
    <connection from="J10_J00" to="out_w0" fromLane="1" toLane="1" via=":J00_10_2" dir="s" state="m"/>
    <connection from="J10_J00" to="out_s0" fromLane="1" toLane="0" via=":J00_13_0" dir="l" state="m"/>
    <connection from="J10_J00" to="out_s0" fromLane="1" toLane="1" via=":J00_13_1" dir="l" state="m"/>
    <connection from="J10_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_15_0" dir="t" state="m"/>
    <connection from="J10_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_16_0" dir="r" state="M"/>
    <connection from="J10_J11" to="J11_J21" fromLane="0" toLane="1" via=":J11_16_1" dir="r" state="M"/>
    <connection from="J10_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_18_0" dir="s" state="M"/>
    <connection from="J10_J11" to="J11_J12" fromLane="0" toLane="1" via=":J11_18_1" dir="s" state="m"/>
    <connection from="J10_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_18_2" dir="s" state="M"/>
    <connection from="J10_J11" to="J11_J01" fromLane="1" toLane="0" via=":J11_21_0" dir="l" state="m"/>
    <connection from="J10_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_21_1" dir="l" state="m"/>
    <connection from="J10_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_23_0" dir="t" state="m"/>
    <connection from="J10_J20" to="out_s2" fromLane="0" toLane="0" via=":J20_24_0" dir="r" state="m"/>
    <connection from="J10_J20" to="out_s2" fromLane="0" toLane="1" via=":J20_24_1" dir="r" state="m"/>
    <connection from="J10_J20" to="J20_J30" fromLane="0" toLane="0" via=":J20_26_0" dir="s" state="m"/>
    <connection from="J10_J20" to="J20_J30" fromLane="0" toLane="1" via=":J20_26_1" dir="s" state="m"/>
    <connection from="J10_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_26_2" dir="s" state="m"/>
    <connection from="J10_J20" to="J20_J21" fromLane="1" toLane="0" via=":J20_29_0" dir="l" state="m"/>
    <connection from="J10_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_29_1" dir="l" state="m"/>
    <connection from="J10_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_31_0" dir="t" state="m"/>
    <connection from="J11_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_8_0" dir="r" state="m"/>
    <connection from="J11_J01" to="J01_J02" fromLane="0" toLane="1" via=":J01_8_1" dir="r" state="m"/>
    <connection from="J11_J01" to="out_w1" fromLane="0" toLane="0" via=":J01_10_0" dir="s" state="m"/>
    <connection from="J11_J01" to="out_w1" fromLane="0" toLane="1" via=":J01_10_1" dir="s" state="m"/>
    <connection from="J11_J01" to="out_w1" fromLane="1" toLane="1" via=":J01_10_2" dir="s" state="m"/>
    <connection from="J11_J01" to="J01_J00" fromLane="1" toLane="0" via=":J01_13_0" dir="l" state="m"/>
    <connection from="J11_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_13_1" dir="l" state="m"/>
    <connection from="J11_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_15_0" dir="t" state="m"/>
    <connection from="J11_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_0_0" dir="r" state="M"/>
    <connection from="J11_J10" to="J10_J00" fromLane="0" toLane="1" via=":J10_0_1" dir="r" state="M"/>
    <connection from="J11_J10" to="out_s1" fromLane="0" toLane="0" via=":J10_2_0" dir="s" state="M"/>
    <connection from="J11_J10" to="out_s1" fromLane="0" toLane="1" via=":J10_2_1" dir="s" state="m"/>
    <connection from="J11_J10" to="out_s1" fromLane="1" toLane="1" via=":J10_2_2" dir="s" state="M"/>
    <connection from="J11_J10" to="J10_J20" fromLane="1" toLane="0" via=":J10_5_0" dir="l" state="m"/>
    <connection from="J11_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_5_1" dir="l" state="m"/>
    <connection from="J11_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_7_0" dir="t" state="m"/>
    <connection from="J11_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_16_0" dir="r" state="M"/>
    <connection from="J11_J12" to="J12_J22" fromLane="0" toLane="1" via=":J12_16_1" dir="r" state="M"/>
    <connection from="J11_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_18_0" dir="s" state="M"/>
    <connection from="J11_J12" to="J12_J13" fromLane="0" toLane="1" via=":J12_18_1" dir="s" state="m"/>
    <connection from="J11_J12" to="J12_J13" fromLane="1" toLane="1" via=":J12_18_2" dir="s" state="M"/>
    <connection from="J11_J12" to="J12_J02" fromLane="1" toLane="0" via=":J12_21_0" dir="l" state="m"/>
    <connection from="J11_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_21_1" dir="l" state="m"/>
    <connection from="J11_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_23_0" dir="t" state="m"/>
    <connection from="J11_J21" to="J21_J20" fromLane="0" toLane="0" via=":J21_24_0" dir="r" state="m"/>
    <connection from="J11_J21" to="J21_J20" fromLane="0" toLane="1" via=":J21_24_1" dir="r" state="m"/>
    <connection from="J11_J21" to="J21_J31" fromLane="0" toLane="0" via=":J21_26_0" dir="s" state="m"/>
    <connection from="J11_J21" to="J21_J31" fromLane="0" toLane="1" via=":J21_26_1" dir="s" state="m"/>
    <connection from="J11_J21" to="J21_J31" fromLane="1" toLane="1" via=":J21_26_2" dir="s" state="m"/>
    <connection from="J11_J21" to="J21_J22" fromLane="1" toLane="0" via=":J21_29_0" dir="l" state="m"/>
    <connection from="J11_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_29_1" dir="l" state="m"/>
    <connection from="J11_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_31_0" dir="t" state="m"/>
    <connection from="J12_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_8_0" dir="r" state="m"/>
    <connection from="J12_J02" to="J02_J03" fromLane="0" toLane="1" via=":J02_8_1" dir="r" state="m"/>
    <connection from="J12_J02" to="out_w2" fromLane="0" toLane="0" via=":J02_10_0" dir="s" state="m"/>
    <connection from="J12_J02" to="out_w2" fromLane="0" toLane="1" via=":J02_10_1" dir="s" state="m"/>
    <connection from="J12_J02" to="out_w2" fromLane="1" toLane="1" via=":J02_10_2" dir="s" state="m"/>
    <connection from="J12_J02" to="J02_J01" fromLane="1" toLane="0" via=":J02_13_0" dir="l" state="m"/>
    <connection from="J12_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_13_1" dir="l" state="m"/>
    <connection from="J12_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_15_0" dir="t" state="m"/>
    <connection from="J12_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_0_0" dir="r" state="M"/>
    <connection from="J12_J11" to="J11_J01" fromLane="0" toLane="1" via=":J11_0_1" dir="r" state="M"/>
    <connection from="J12_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_2_0" dir="s" state="M"/>
    <connection from="J12_J11" to="J11_J10" fromLane="0" toLane="1" via=":J11_2_1" dir="s" state="m"/>
    <connection from="J12_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_2_2" dir="s" state="M"/>
    <connection from="J12_J11" to="J11_J21" fromLane="1" toLane="0" via=":J11_5_0" dir="l" state="m"/>
    <connection from="J12_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_5_1" dir="l" state="m"/>
    <connection from="J12_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_7_0" dir="t" state="m"/>
    <connection from="J12_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_16_0" dir="r" state="M"/>
    <connection from="J12_J13" to="J13_J23" fromLane="0" toLane="1" via=":J13_16_1" dir="r" state="M"/>
    <connection from="J12_J13" to="out_n1" fromLane="0" toLane="0" via=":J13_18_0" dir="s" state="M"/>
    <connection from="J12_J13" to="out_n1" fromLane="0" toLane="1" via=":J13_18_1" dir="s" state="m"/>
    <connection from="J12_J13" to="out_n1" fromLane="1" toLane="1" via=":J13_18_2" dir="s" state="M"/>
    <connection from="J12_J13" to="J13_J03" fromLane="1" toLane="0" via=":J13_21_0" dir="l" state="m"/>
    <connection from="J12_J13" to="J13_J03" fromLane="1" toLane="1" via=":J13_21_1" dir="l" state="m"/>
    <connection from="J12_J13" to="J13_J12" fromLane="1" toLane="1" via=":J13_23_0" dir="t" state="m"/>
    <connection from="J12_J22" to="J22_J21" fromLane="0" toLane="0" via=":J22_24_0" dir="r" state="m"/>
    <connection from="J12_J22" to="J22_J21" fromLane="0" toLane="1" via=":J22_24_1" dir="r" state="m"/>
    <connection from="J12_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_26_0" dir="s" state="m"/>
    <connection from="J12_J22" to="J22_J32" fromLane="0" toLane="1" via=":J22_26_1" dir="s" state="m"/>
    <connection from="J12_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_26_2" dir="s" state="m"/>
    <connection from="J12_J22" to="J22_J23" fromLane="1" toLane="0" via=":J22_29_0" dir="l" state="m"/>
    <connection from="J12_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_29_1" dir="l" state="m"/>
    <connection from="J12_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_31_0" dir="t" state="m"/>
    <connection from="J13_J03" to="out_n0" fromLane="0" toLane="0" via=":J03_8_0" dir="r" state="m"/>
    <connection from="J13_J03" to="out_n0" fromLane="0" toLane="1" via=":J03_8_1" dir="r" state="m"/>
    <connection from="J13_J03" to="out_w3" fromLane="0" toLane="0" via=":J03_10_0" dir="s" state="m"/>
    <connection from="J13_J03" to="out_w3" fromLane="0" toLane="1" via=":J03_10_1" dir="s" state="m"/>
    <connection from="J13_J03" to="out_w3" fromLane="1" toLane="1" via=":J03_10_2" dir="s" state="m"/>
    <connection from="J13_J03" to="J03_J02" fromLane="1" toLane="0" via=":J03_13_0" dir="l" state="m"/>
    <connection from="J13_J03" to="J03_J02" fromLane="1" toLane="1" via=":J03_13_1" dir="l" state="m"/>
    <connection from="J13_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_15_0" dir="t" state="m"/>
    <connection from="J13_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_0_0" dir="r" state="M"/>
    <connection from="J13_J12" to="J12_J02" fromLane="0" toLane="1" via=":J12_0_1" dir="r" state="M"/>
    <connection from="J13_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_2_0" dir="s" state="M"/>
    <connection from="J13_J12" to="J12_J11" fromLane="0" toLane="1" via=":J12_2_1" dir="s" state="m"/>
    <connection from="J13_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_2_2" dir="s" state="M"/>
    <connection from="J13_J12" to="J12_J22" fromLane="1" toLane="0" via=":J12_5_0" dir="l" state="m"/>
    <connection from="J13_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_5_1" dir="l" state="m"/>
    <connection from="J13_J12" to="J12_J13" fromLane="1" toLane="1" via=":J12_7_0" dir="t" state="m"/>
    <connection from="J13_J23" to="J23_J22" fromLane="0" toLane="0" via=":J23_24_0" dir="r" state="m"/>
    <connection from="J13_J23" to="J23_J22" fromLane="0" toLane="1" via=":J23_24_1" dir="r" state="m"/>
    <connection from="J13_J23" to="J23_J33" fromLane="0" toLane="0" via=":J23_26_0" dir="s" state="m"/>
    <connection from="J13_J23" to="J23_J33" fromLane="0" toLane="1" via=":J23_26_1" dir="s" state="m"/>
    <connection from="J13_J23" to="J23_J33" fromLane="1" toLane="1" via=":J23_26_2" dir="s" state="m"/>
    <connection from="J13_J23" to="out_n2" fromLane="1" toLane="0" via=":J23_29_0" dir="l" state="m"/>
    <connection from="J13_J23" to="out_n2" fromLane="1" toLane="1" via=":J23_29_1" dir="l" state="m"/>
    <connection from="J13_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_31_0" dir="t" state="m"/>
    <connection from="J20_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_8_0" dir="r" state="m"/>
    <connection from="J20_J10" to="J10_J11" fromLane="0" toLane="1" via=":J10_8_1" dir="r" state="m"/>
    <connection from="J20_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_10_0" dir="s" state="m"/>
    <connection from="J20_J10" to="J10_J00" fromLane="0" toLane="1" via=":J10_10_1" dir="s" state="m"/>
    <connection from="J20_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_10_2" dir="s" state="m"/>
    <connection from="J20_J10" to="out_s1" fromLane="1" toLane="0" via=":J10_13_0" dir="l" state="m"/>
    <connection from="J20_J10" to="out_s1" fromLane="1" toLane="1" via=":J10_13_1" dir="l" state="m"/>
    <connection from="J20_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_15_0" dir="t" state="m"/>
    <connection from="J20_J21" to="J21_J31" fromLane="0" toLane="0" via=":J21_16_0" dir="r" state="M"/>
    <connection from="J20_J21" to="J21_J31" fromLane="0" toLane="1" via=":J21_16_1" dir="r" state="M"/>
    <connection from="J20_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_18_0" dir="s" state="M"/>
    <connection from="J20_J21" to="J21_J22" fromLane="0" toLane="1" via=":J21_18_1" dir="s" state="m"/>
    <connection from="J20_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_18_2" dir="s" state="M"/>
    <connection from="J20_J21" to="J21_J11" fromLane="1" toLane="0" via=":J21_21_0" dir="l" state="m"/>
    <connection from="J20_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_21_1" dir="l" state="m"/>
    <connection from="J20_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_23_0" dir="t" state="m"/>
    <connection from="J20_J30" to="out_s3" fromLane="0" toLane="0" via=":J30_24_0" dir="r" state="m"/>
    <connection from="J20_J30" to="out_s3" fromLane="0" toLane="1" via=":J30_24_1" dir="r" state="m"/>
    <connection from="J20_J30" to="out_e0" fromLane="0" toLane="0" via=":J30_26_0" dir="s" state="m"/>
    <connection from="J20_J30" to="out_e0" fromLane="0" toLane="1" via=":J30_26_1" dir="s" state="m"/>
    <connection from="J20_J30" to="out_e0" fromLane="1" toLane="1" via=":J30_26_2" dir="s" state="m"/>
    <connection from="J20_J30" to="J30_J31" fromLane="1" toLane="0" via=":J30_29_0" dir="l" state="m"/>
    <connection from="J20_J30" to="J30_J31" fromLane="1" toLane="1" via=":J30_29_1" dir="l" state="m"/>
    <connection from="J20_J30" to="J30_J20" fromLane="1" toLane="1" via=":J30_31_0" dir="t" state="m"/>
    <connection from="J21_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_8_0" dir="r" state="m"/>
    <connection from="J21_J11" to="J11_J12" fromLane="0" toLane="1" via=":J11_8_1" dir="r" state="m"/>
    <connection from="J21_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_10_0" dir="s" state="m"/>
    <connection from="J21_J11" to="J11_J01" fromLane="0" toLane="1" via=":J11_10_1" dir="s" state="m"/>
    <connection from="J21_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_10_2" dir="s" state="m"/>
    <connection from="J21_J11" to="J11_J10" fromLane="1" toLane="0" via=":J11_13_0" dir="l" state="m"/>
    <connection from="J21_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_13_1" dir="l" state="m"/>
    <connection from="J21_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_15_0" dir="t" state="m"/>
    <connection from="J21_J20" to="J20_J10" fromLane="0" toLane="0" via=":J20_0_0" dir="r" state="M"/>
    <connection from="J21_J20" to="J20_J10" fromLane="0" toLane="1" via=":J20_0_1" dir="r" state="M"/>
    <connection from="J21_J20" to="out_s2" fromLane="0" toLane="0" via=":J20_2_0" dir="s" state="M"/>
    <connection from="J21_J20" to="out_s2" fromLane="0" toLane="1" via=":J20_2_1" dir="s" state="m"/>
    <connection from="J21_J20" to="out_s2" fromLane="1" toLane="1" via=":J20_2_2" dir="s" state="M"/>
    <connection from="J21_J20" to="J20_J30" fromLane="1" toLane="0" via=":J20_5_0" dir="l" state="m"/>
    <connection from="J21_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_5_1" dir="l" state="m"/>
    <connection from="J21_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_7_0" dir="t" state="m"/>
    <connection from="J21_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_16_0" dir="r" state="M"/>
    <connection from="J21_J22" to="J22_J32" fromLane="0" toLane="1" via=":J22_16_1" dir="r" state="M"/>
    <connection from="J21_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_18_0" dir="s" state="M"/>
    <connection from="J21_J22" to="J22_J23" fromLane="0" toLane="1" via=":J22_18_1" dir="s" state="m"/>
    <connection from="J21_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_18_2" dir="s" state="M"/>
    <connection from="J21_J22" to="J22_J12" fromLane="1" toLane="0" via=":J22_21_0" dir="l" state="m"/>
    <connection from="J21_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_21_1" dir="l" state="m"/>
    <connection from="J21_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_23_0" dir="t" state="m"/>
    <connection from="J21_J31" to="J31_J30" fromLane="0" toLane="0" via=":J31_24_0" dir="r" state="m"/>
    <connection from="J21_J31" to="J31_J30" fromLane="0" toLane="1" via=":J31_24_1" dir="r" state="m"/>
    <connection from="J21_J31" to="out_e1" fromLane="0" toLane="0" via=":J31_26_0" dir="s" state="m"/>
    <connection from="J21_J31" to="out_e1" fromLane="0" toLane="1" via=":J31_26_1" dir="s" state="m"/>
    <connection from="J21_J31" to="out_e1" fromLane="1" toLane="1" via=":J31_26_2" dir="s" state="m"/>
    <connection from="J21_J31" to="J31_J32" fromLane="1" toLane="0" via=":J31_29_0" dir="l" state="m"/>
    <connection from="J21_J31" to="J31_J32" fromLane="1" toLane="1" via=":J31_29_1" dir="l" state="m"/>
    <connection from="J21_J31" to="J31_J21" fromLane="1" toLane="1" via=":J31_31_0" dir="t" state="m"/>
    <connection from="J22_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_8_0" dir="r" state="m"/>
    <connection from="J22_J12" to="J12_J13" fromLane="0" toLane="1" via=":J12_8_1" dir="r" state="m"/>
    <connection from="J22_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_10_0" dir="s" state="m"/>
    <connection from="J22_J12" to="J12_J02" fromLane="0" toLane="1" via=":J12_10_1" dir="s" state="m"/>
    <connection from="J22_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_10_2" dir="s" state="m"/>
    <connection from="J22_J12" to="J12_J11" fromLane="1" toLane="0" via=":J12_13_0" dir="l" state="m"/>
    <connection from="J22_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_13_1" dir="l" state="m"/>
    <connection from="J22_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_15_0" dir="t" state="m"/>
    <connection from="J22_J21" to="J21_J11" fromLane="0" toLane="0" via=":J21_0_0" dir="r" state="M"/>
    <connection from="J22_J21" to="J21_J11" fromLane="0" toLane="1" via=":J21_0_1" dir="r" state="M"/>
    <connection from="J22_J21" to="J21_J20" fromLane="0" toLane="0" via=":J21_2_0" dir="s" state="M"/>
    <connection from="J22_J21" to="J21_J20" fromLane="0" toLane="1" via=":J21_2_1" dir="s" state="m"/>
    <connection from="J22_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_2_2" dir="s" state="M"/>
    <connection from="J22_J21" to="J21_J31" fromLane="1" toLane="0" via=":J21_5_0" dir="l" state="m"/>
    <connection from="J22_J21" to="J21_J31" fromLane="1" toLane="1" via=":J21_5_1" dir="l" state="m"/>
    <connection from="J22_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_7_0" dir="t" state="m"/>
    <connection from="J22_J23" to="J23_J33" fromLane="0" toLane="0" via=":J23_16_0" dir="r" state="M"/>
    <connection from="J22_J23" to="J23_J33" fromLane="0" toLane="1" via=":J23_16_1" dir="r" state="M"/>
    <connection from="J22_J23" to="out_n2" fromLane="0" toLane="0" via=":J23_18_0" dir="s" state="M"/>
    <connection from="J22_J23" to="out_n2" fromLane="0" toLane="1" via=":J23_18_1" dir="s" state="m"/>
    <connection from="J22_J23" to="out_n2" fromLane="1" toLane="1" via=":J23_18_2" dir="s" state="M"/>
    <connection from="J22_J23" to="J23_J13" fromLane="1" toLane="0" via=":J23_21_0" dir="l" state="m"/>
    <connection from="J22_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_21_1" dir="l" state="m"/>
    <connection from="J22_J23" to="J23_J22" fromLane="1" toLane="1" via=":J23_23_0" dir="t" state="m"/>
    <connection from="J22_J32" to="J32_J31" fromLane="0" toLane="0" via=":J32_24_0" dir="r" state="m"/>
    <connection from="J22_J32" to="J32_J31" fromLane="0" toLane="1" via=":J32_24_1" dir="r" state="m"/>
    <connection from="J22_J32" to="out_e2" fromLane="0" toLane="0" via=":J32_26_0" dir="s" state="m"/>
    <connection from="J22_J32" to="out_e2" fromLane="0" toLane="1" via=":J32_26_1" dir="s" state="m"/>
    <connection from="J22_J32" to="out_e2" fromLane="1" toLane="1" via=":J32_26_2" dir="s" state="m"/>
    <connection from="J22_J32" to="J32_J33" fromLane="1" toLane="0" via=":J32_29_0" dir="l" state="m"/>
    <connection from="J22_J32" to="J32_J33" fromLane="1" toLane="1" via=":J32_29_1" dir="l" state="m"/>
    <connection from="J22_J32" to="J32_J22" fromLane="1" toLane="1" via=":J32_31_0" dir="t" state="m"/>
    <connection from="J23_J13" to="out_n1" fromLane="0" toLane="0" via=":J13_8_0" dir="r" state="m"/>
    <connection from="J23_J13" to="out_n1" fromLane="0" toLane="1" via=":J13_8_1" dir="r" state="m"/>
    <connection from="J23_J13" to="J13_J03" fromLane="0" toLane="0" via=":J13_10_0" dir="s" state="m"/>
    <connection from="J23_J13" to="J13_J03" fromLane="0" toLane="1" via=":J13_10_1" dir="s" state="m"/>
    <connection from="J23_J13" to="J13_J03" fromLane="1" toLane="1" via=":J13_10_2" dir="s" state="m"/>
    <connection from="J23_J13" to="J13_J12" fromLane="1" toLane="0" via=":J13_13_0" dir="l" state="m"/>
    <connection from="J23_J13" to="J13_J12" fromLane="1" toLane="1" via=":J13_13_1" dir="l" state="m"/>
    <connection from="J23_J13" to="J13_J23" fromLane="1" toLane="1" via=":J13_15_0" dir="t" state="m"/>
    <connection from="J23_J22" to="J22_J12" fromLane="0" toLane="0" via=":J22_0_0" dir="r" state="M"/>
    <connection from="J23_J22" to="J22_J12" fromLane="0" toLane="1" via=":J22_0_1" dir="r" state="M"/>
    <connection from="J23_J22" to="J22_J21" fromLane="0" toLane="0" via=":J22_2_0" dir="s" state="M"/>
    <connection from="J23_J22" to="J22_J21" fromLane="0" toLane="1" via=":J22_2_1" dir="s" state="m"/>
    <connection from="J23_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_2_2" dir="s" state="M"/>
    <connection from="J23_J22" to="J22_J32" fromLane="1" toLane="0" via=":J22_5_0" dir="l" state="m"/>
    <connection from="J23_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_5_1" dir="l" state="m"/>
    <connection from="J23_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_7_0" dir="t" state="m"/>
    <connection from="J23_J33" to="J33_J32" fromLane="0" toLane="0" via=":J33_24_0" dir="r" state="m"/>
    <connection from="J23_J33" to="J33_J32" fromLane="0" toLane="1" via=":J33_24_1" dir="r" state="m"/>
    <connection from="J23_J33" to="out_e3" fromLane="0" toLane="0" via=":J33_26_0" dir="s" state="m"/>
    <connection from="J23_J33" to="out_e3" fromLane="0" toLane="1" via=":J33_26_1" dir="s" state="m"/>
    <connection from="J23_J33" to="out_e3" fromLane="1" toLane="1" via=":J33_26_2" dir="s" state="m"/>
    <connection from="J23_J33" to="out_n3" fromLane="1" toLane="0" via=":J33_29_0" dir="l" state="m"/>
    <connection from="J23_J33" to="out_n3" fromLane="1" toLane="1" via=":J33_29_1" dir="l" state="m"/>
    <connection from="J23_J33" to="J33_J23" fromLane="1" toLane="1" via=":J33_31_0" dir="t" state="m"/>
    <connection from="J30_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_8_0" dir="r" state="m"/>
    <connection from="J30_J20" to="J20_J21" fromLane="0" toLane="1" via=":J20_8_1" dir="r" state="m"/>
    <connection from="J30_J20" to="J20_J10" fromLane="0" toLane="0" via=":J20_10_0" dir="s" state="m"/>
    <connection from="J30_J20" to="J20_J10" fromLane="0" toLane="1" via=":J20_10_1" dir="s" state="m"/>
    <connection from="J30_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_10_2" dir="s" state="m"/>
    <connection from="J30_J20" to="out_s2" fromLane="1" toLane="0" via=":J20_13_0" dir="l" state="m"/>
    <connection from="J30_J20" to="out_s2" fromLane="1" toLane="1" via=":J20_13_1" dir="l" state="m"/>
    <connection from="J30_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_15_0" dir="t" state="m"/>
    <connection from="J30_J31" to="out_e1" fromLane="0" toLane="0" via=":J31_16_0" dir="r" state="M"/>
    <connection from="J30_J31" to="out_e1" fromLane="0" toLane="1" via=":J31_16_1" dir="r" state="M"/>
    <connection from="J30_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_18_0" dir="s" state="M"/>
    <connection from="J30_J31" to="J31_J32" fromLane="0" toLane="1" via=":J31_18_1" dir="s" state="m"/>
    <connection from="J30_J31" to="J31_J32" fromLane="1" toLane="1" via=":J31_18_2" dir="s" state="M"/>
    <connection from="J30_J31" to="J31_J21" fromLane="1" toLane="0" via=":J31_21_0" dir="l" state="m"/>
    <connection from="J30_J31" to="J31_J21" fromLane="1" toLane="1" via=":J31_21_1" dir="l" state="m"/>
    <connection from="J30_J31" to="J31_J30" fromLane="1" toLane="1" via=":J31_23_0" dir="t" state="m"/>
    <connection from="J31_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_8_0" dir="r" state="m"/>
    <connection from="J31_J21" to="J21_J22" fromLane="0" toLane="1" via=":J21_8_1" dir="r" state="m"/>
    <connection from="J31_J21" to="J21_J11" fromLane="0" toLane="0" via=":J21_10_0" dir="s" state="m"/>
    <connection from="J31_J21" to="J21_J11" fromLane="0" toLane="1" via=":J21_10_1" dir="s" state="m"/>
    <connection from="J31_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_10_2" dir="s" state="m"/>
    <connection from="J31_J21" to="J21_J20" fromLane="1" toLane="0" via=":J21_13_0" dir="l" state="m"/>
    <connection from="J31_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_13_1" dir="l" state="m"/>
    <connection from="J31_J21" to="J21_J31" fromLane="1" toLane="1" via=":J21_15_0" dir="t" state="m"/>
    <connection from="J31_J30" to="J30_J20" fromLane="0" toLane="0" via=":J30_0_0" dir="r" state="M"/>
    <connection from="J31_J30" to="J30_J20" fromLane="0" toLane="1" via=":J30_0_1" dir="r" state="M"/>
    <connection from="J31_J30" to="out_s3" fromLane="0" toLane="0" via=":J30_2_0" dir="s" state="M"/>
    <connection from="J31_J30" to="out_s3" fromLane="0" toLane="1" via=":J30_2_1" dir="s" state="m"/>
    <connection from="J31_J30" to="out_s3" fromLane="1" toLane="1" via=":J30_2_2" dir="s" state="M"/>
    <connection from="J31_J30" to="out_e0" fromLane="1" toLane="0" via=":J30_5_0" dir="l" state="m"/>
    <connection from="J31_J30" to="out_e0" fromLane="1" toLane="1" via=":J30_5_1" dir="l" state="m"/>
    <connection from="J31_J30" to="J30_J31" fromLane="1" toLane="1" via=":J30_7_0" dir="t" state="m"/>
    <connection from="J31_J32" to="out_e2" fromLane="0" toLane="0" via=":J32_16_0" dir="r" state="M"/>
    <connection from="J31_J32" to="out_e2" fromLane="0" toLane="1" via=":J32_16_1" dir="r" state="M"/>
    <connection from="J31_J32" to="J32_J33" fromLane="0" toLane="0" via=":J32_18_0" dir="s" state="M"/>
    <connection from="J31_J32" to="J32_J33" fromLane="0" toLane="1" via=":J32_18_1" dir="s" state="m"/>
    <connection from="J31_J32" to="J32_J33" fromLane="1" toLane="1" via=":J32_18_2" dir="s" state="M"/>
    <connection from="J31_J32" to="J32_J22" fromLane="1" toLane="0" via=":J32_21_0" dir="l" state="m"/>
    <connection from="J31_J32" to="J32_J22" fromLane="1" toLane="1" via=":J32_21_1" dir="l" state="m"/>
    <connection from="J31_J32" to="J32_J31" fromLane="1" toLane="1" via=":J32_23_0" dir="t" state="m"/>
    <connection from="J32_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_8_0" dir="r" state="m"/>
    <connection from="J32_J22" to="J22_J23" fromLane="0" toLane="1" via=":J22_8_1" dir="r" state="m"/>
    <connection from="J32_J22" to="J22_J12" fromLane="0" toLane="0" via=":J22_10_0" dir="s" state="m"/>
    <connection from="J32_J22" to="J22_J12" fromLane="0" toLane="1" via=":J22_10_1" dir="s" state="m"/>
    <connection from="J32_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_10_2" dir="s" state="m"/>
    <connection from="J32_J22" to="J22_J21" fromLane="1" toLane="0" via=":J22_13_0" dir="l" state="m"/>
    <connection from="J32_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_13_1" dir="l" state="m"/>
    <connection from="J32_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_15_0" dir="t" state="m"/>
    <connection from="J32_J31" to="J31_J21" fromLane="0" toLane="0" via=":J31_0_0" dir="r" state="M"/>
    <connection from="J32_J31" to="J31_J21" fromLane="0" toLane="1" via=":J31_0_1" dir="r" state="M"/>
    <connection from="J32_J31" to="J31_J30" fromLane="0" toLane="0" via=":J31_2_0" dir="s" state="M"/>
    <connection from="J32_J31" to="J31_J30" fromLane="0" toLane="1" via=":J31_2_1" dir="s" state="m"/>
    <connection from="J32_J31" to="J31_J30" fromLane="1" toLane="1" via=":J31_2_2" dir="s" state="M"/>
    <connection from="J32_J31" to="out_e1" fromLane="1" toLane="0" via=":J31_5_0" dir="l" state="m"/>
    <connection from="J32_J31" to="out_e1" fromLane="1" toLane="1" via=":J31_5_1" dir="l" state="m"/>
    <connection from="J32_J31" to="J31_J32" fromLane="1" toLane="1" via=":J31_7_0" dir="t" state="m"/>
    <connection from="J32_J33" to="out_e3" fromLane="0" toLane="0" via=":J33_16_0" dir="r" state="M"/>
    <connection from="J32_J33" to="out_e3" fromLane="0" toLane="1" via=":J33_16_1" dir="r" state="M"/>
    <connection from="J32_J33" to="out_n3" fromLane="0" toLane="0" via=":J33_18_0" dir="s" state="M"/>
    <connection from="J32_J33" to="out_n3" fromLane="0" toLane="1" via=":J33_18_1" dir="s" state="m"/>
    <connection from="J32_J33" to="out_n3" fromLane="1" toLane="1" via=":J33_18_2" dir="s" state="M"/>
    <connection from="J32_J33" to="J33_J23" fromLane="1" toLane="0" via=":J33_21_0" dir="l" state="m"/>
    <connection from="J32_J33" to="J33_J23" fromLane="1" toLane="1" via=":J33_21_1" dir="l" state="m"/>
    <connection from="J32_J33" to="J33_J32" fromLane="1" toLane="1" via=":J33_23_0" dir="t" state="m"/>
    <connection from="J33_J23" to="out_n2" fromLane="0" toLane="0" via=":J23_8_0" dir="r" state="m"/>
    <connection from="J33_J23" to="out_n2" fromLane="0" toLane="1" via=":J23_8_1" dir="r" state="m"/>
    <connection from="J33_J23" to="J23_J13" fromLane="0" toLane="0" via=":J23_10_0" dir="s" state="m"/>
    <connection from="J33_J23" to="J23_J13" fromLane="0" toLane="1" via=":J23_10_1" dir="s" state="m"/>
    <connection from="J33_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_10_2" dir="s" state="m"/>
    <connection from="J33_J23" to="J23_J22" fromLane="1" toLane="0" via=":J23_13_0" dir="l" state="m"/>
    <connection from="J33_J23" to="J23_J22" fromLane="1" toLane="1" via=":J23_13_1" dir="l" state="m"/>
    <connection from="J33_J23" to="J23_J33" fromLane="1" toLane="1" via=":J23_15_0" dir="t" state="m"/>
    <connection from="J33_J32" to="J32_J22" fromLane="0" toLane="0" via=":J32_0_0" dir="r" state="M"/>
    <connection from="J33_J32" to="J32_J22" fromLane="0" toLane="1" via=":J32_0_1" dir="r" state="M"/>
    <connection from="J33_J32" to="J32_J31" fromLane="0" toLane="0" via=":J32_2_0" dir="s" state="M"/>
    <connection from="J33_J32" to="J32_J31" fromLane="0" toLane="1" via=":J32_2_1" dir="s" state="m"/>
    <connection from="J33_J32" to="J32_J31" fromLane="1" toLane="1" via=":J32_2_2" dir="s" state="M"/>
    <connection from="J33_J32" to="out_e2" fromLane="1" toLane="0" via=":J32_5_0" dir="l" state="m"/>
    <connection from="J33_J32" to="out_e2" fromLane="1" toLane="1" via=":J32_5_1" dir="l" state="m"/>
    <connection from="J33_J32" to="J32_J33" fromLane="1" toLane="1" via=":J32_7_0" dir="t" state="m"/>
    <connection from="in_e0" to="J30_J31" fromLane="0" toLane="0" via=":J30_8_0" dir="r" state="m"/>
    <connection from="in_e0" to="J30_J31" fromLane="0" toLane="1" via=":J30_8_1" dir="r" state="m"/>
    <connection from="in_e0" to="J30_J20" fromLane="0" toLane="0" via=":J30_10_0" dir="s" state="m"/>
    <connection from="in_e0" to="J30_J20" fromLane="0" toLane="1" via=":J30_10_1" dir="s" state="m"/>
    <connection from="in_e0" to="J30_J20" fromLane="1" toLane="1" via=":J30_10_2" dir="s" state="m"/>
    <connection from="in_e0" to="out_s3" fromLane="1" toLane="0" via=":J30_13_0" dir="l" state="m"/>
    <connection from="in_e0" to="out_s3" fromLane="1" toLane="1" via=":J30_13_1" dir="l" state="m"/>
    <connection from="in_e0" to="out_e0" fromLane="1" toLane="1" via=":J30_15_0" dir="t" state="m"/>
    <connection from="in_e1" to="J31_J32" fromLane="0" toLane="0" via=":J31_8_0" dir="r" state="m"/>
    <connection from="in_e1" to="J31_J32" fromLane="0" toLane="1" via=":J31_8_1" dir="r" state="m"/>
    <connection from="in_e1" to="J31_J21" fromLane="0" toLane="0" via=":J31_10_0" dir="s" state="m"/>
    <connection from="in_e1" to="J31_J21" fromLane="0" toLane="1" via=":J31_10_1" dir="s" state="m"/>
    <connection from="in_e1" to="J31_J21" fromLane="1" toLane="1" via=":J31_10_2" dir="s" state="m"/>
    <connection from="in_e1" to="J31_J30" fromLane="1" toLane="0" via=":J31_13_0" dir="l" state="m"/>
    <connection from="in_e1" to="J31_J30" fromLane="1" toLane="1" via=":J31_13_1" dir="l" state="m"/>
    <connection from="in_e1" to="out_e1" fromLane="1" toLane="1" via=":J31_15_0" dir="t" state="m"/>
    <connection from="in_e2" to="J32_J33" fromLane="0" toLane="0" via=":J32_8_0" dir="r" state="m"/>
    <connection from="in_e2" to="J32_J33" fromLane="0" toLane="1" via=":J32_8_1" dir="r" state="m"/>
    <connection from="in_e2" to="J32_J22" fromLane="0" toLane="0" via=":J32_10_0" dir="s" state="m"/>
    <connection from="in_e2" to="J32_J22" fromLane="0" toLane="1" via=":J32_10_1" dir="s" state="m"/>
    <connection from="in_e2" to="J32_J22" fromLane="1" toLane="1" via=":J32_10_2" dir="s" state="m"/>
    <connection from="in_e2" to="J32_J31" fromLane="1" toLane="0" via=":J32_13_0" dir="l" state="m"/>
    <connection from="in_e2" to="J32_J31" fromLane="1" toLane="1" via=":J32_13_1" dir="l" state="m"/>
    <connection from="in_e2" to="out_e2" fromLane="1" toLane="1" via=":J32_15_0" dir="t" state="m"/>
    <connection from="in_e3" to="out_n3" fromLane="0" toLane="0" via=":J33_8_0" dir="r" state="m"/>
    <connection from="in_e3" to="out_n3" fromLane="0" toLane="1" via=":J33_8_1" dir="r" state="m"/>
    <connection from="in_e3" to="J33_J23" fromLane="0" toLane="0" via=":J33_10_0" dir="s" state="m"/>
    <connection from="in_e3" to="J33_J23" fromLane="0" toLane="1" via=":J33_10_1" dir="s" state="m"/>
    <connection from="in_e3" to="J33_J23" fromLane="1" toLane="1" via=":J33_10_2" dir="s" state="m"/>
    <connection from="in_e3" to="J33_J32" fromLane="1" toLane="0" via=":J33_13_0" dir="l" state="m"/>
    <connection from="in_e3" to="J33_J32" fromLane="1" toLane="1" via=":J33_13_1" dir="l" state="m"/>
    <connection from="in_e3" to="out_e3" fromLane="1" toLane="1" via=":J33_15_0" dir="t" state="m"/>
    <connection from="in_n0" to="out_w3" fromLane="0" toLane="0" via=":J03_0_0" dir="r" state="M"/>
    <connection from="in_n0" to="out_w3" fromLane="0" toLane="1" via=":J03_0_1" dir="r" state="M"/>
    <connection from="in_n0" to="J03_J02" fromLane="0" toLane="0" via=":J03_2_0" dir="s" state="M"/>
    <connection from="in_n0" to="J03_J02" fromLane="0" toLane="1" via=":J03_2_1" dir="s" state="m"/>
    <connection from="in_n0" to="J03_J02" fromLane="1" toLane="1" via=":J03_2_2" dir="s" state="M"/>
    <connection from="in_n0" to="J03_J13" fromLane="1" toLane="0" via=":J03_5_0" dir="l" state="m"/>
    <connection from="in_n0" to="J03_J13" fromLane="1" toLane="1" via=":J03_5_1" dir="l" state="m"/>
    <connection from="in_n0" to="out_n0" fromLane="1" toLane="1" via=":J03_7_0" dir="t" state="m"/>
    <connection from="in_n1" to="J13_J03" fromLane="0" toLane="0" via=":J13_0_0" dir="r" state="M"/>
    <connection from="in_n1" to="J13_J03" fromLane="0" toLane="1" via=":J13_0_1" dir="r" state="M"/>
    <connection from="in_n1" to="J13_J12" fromLane="0" toLane="0" via=":J13_2_0" dir="s" state="M"/>
    <connection from="in_n1" to="J13_J12" fromLane="0" toLane="1" via=":J13_2_1" dir="s" state="m"/>
    <connection from="in_n1" to="J13_J12" fromLane="1" toLane="1" via=":J13_2_2" dir="s" state="M"/>
    <connection from="in_n1" to="J13_J23" fromLane="1" toLane="0" via=":J13_5_0" dir="l" state="m"/>
    <connection from="in_n1" to="J13_J23" fromLane="1" toLane="1" via=":J13_5_1" dir="l" state="m"/>
    <connection from="in_n1" to="out_n1" fromLane="1" toLane="1" via=":J13_7_0" dir="t" state="m"/>
    <connection from="in_n2" to="J23_J13" fromLane="0" toLane="0" via=":J23_0_0" dir="r" state="M"/>
    <connection from="in_n2" to="J23_J13" fromLane="0" toLane="1" via=":J23_0_1" dir="r" state="M"/>
    <connection from="in_n2" to="J23_J22" fromLane="0" toLane="0" via=":J23_2_0" dir="s" state="M"/>
    <connection from="in_n2" to="J23_J22" fromLane="0" toLane="1" via=":J23_2_1" dir="s" state="m"/>
    <connection from="in_n2" to="J23_J22" fromLane="1" toLane="1" via=":J23_2_2" dir="s" state="M"/>
    <connection from="in_n2" to="J23_J33" fromLane="1" toLane="0" via=":J23_5_0" dir="l" state="m"/>
    <connection from="in_n2" to="J23_J33" fromLane="1" toLane="1" via=":J23_5_1" dir="l" state="m"/>
    <connection from="in_n2" to="out_n2" fromLane="1" toLane="1" via=":J23_7_0" dir="t" state="m"/>
    <connection from="in_n3" to="J33_J23" fromLane="0" toLane="0" via=":J33_0_0" dir="r" state="M"/>
    <connection from="in_n3" to="J33_J23" fromLane="0" toLane="1" via=":J33_0_1" dir="r" state="M"/>
    <connection from="in_n3" to="J33_J32" fromLane="0" toLane="0" via=":J33_2_0" dir="s" state="M"/>
    <connection from="in_n3" to="J33_J32" fromLane="0" toLane="1" via=":J33_2_1" dir="s" state="m"/>
    <connection from="in_n3" to="J33_J32" fromLane="1" toLane="1" via=":J33_2_2" dir="s" state="M"/>
    <connection from="in_n3" to="out_e3" fromLane="1" toLane="0" via=":J33_5_0" dir="l" state="m"/>
    <connection from="in_n3" to="out_e3" fromLane="1" toLane="1" via=":J33_5_1" dir="l" state="m"/>
    <connection from="in_n3" to="out_n3" fromLane="1" toLane="1" via=":J33_7_0" dir="t" state="m"/>
    <connection from="in_s0" to="J00_J10" fromLane="0" toLane="0" via=":J00_16_0" dir="r" state="M"/>
    <connection from="in_s0" to="J00_J10" fromLane="0" toLane="1" via=":J00_16_1" dir="r" state="M"/>
    <connection from="in_s0" to="J00_J01" fromLane="0" toLane="0" via=":J00_18_0" dir="s" state="M"/>
    <connection from="in_s0" to="J00_J01" fromLane="0" toLane="1" via=":J00_18_1" dir="s" state="m"/>
    <connection from="in_s0" to="J00_J01" fromLane="1" toLane="1" via=":J00_18_2" dir="s" state="M"/>
    <connection from="in_s0" to="out_w0" fromLane="1" toLane="0" via=":J00_21_0" dir="l" state="m"/>
    <connection from="in_s0" to="out_w0" fromLane="1" toLane="1" via=":J00_21_1" dir="l" state="m"/>
    <connection from="in_s0" to="out_s0" fromLane="1" toLane="1" via=":J00_23_0" dir="t" state="m"/>
    <connection from="in_s1" to="J10_J20" fromLane="0" toLane="0" via=":J10_16_0" dir="r" state="M"/>
    <connection from="in_s1" to="J10_J20" fromLane="0" toLane="1" via=":J10_16_1" dir="r" state="M"/>
    <connection from="in_s1" to="J10_J11" fromLane="0" toLane="0" via=":J10_18_0" dir="s" state="M"/>
    <connection from="in_s1" to="J10_J11" fromLane="0" toLane="1" via=":J10_18_1" dir="s" state="m"/>
    <connection from="in_s1" to="J10_J11" fromLane="1" toLane="1" via=":J10_18_2" dir="s" state="M"/>
    <connection from="in_s1" to="J10_J00" fromLane="1" toLane="0" via=":J10_21_0" dir="l" state="m"/>
    <connection from="in_s1" to="J10_J00" fromLane="1" toLane="1" via=":J10_21_1" dir="l" state="m"/>
    <connection from="in_s1" to="out_s1" fromLane="1" toLane="1" via=":J10_23_0" dir="t" state="m"/>
    <connection from="in_s2" to="J20_J30" fromLane="0" toLane="0" via=":J20_16_0" dir="r" state="M"/>
    <connection from="in_s2" to="J20_J30" fromLane="0" toLane="1" via=":J20_16_1" dir="r" state="M"/>
    <connection from="in_s2" to="J20_J21" fromLane="0" toLane="0" via=":J20_18_0" dir="s" state="M"/>
    <connection from="in_s2" to="J20_J21" fromLane="0" toLane="1" via=":J20_18_1" dir="s" state="m"/>
    <connection from="in_s2" to="J20_J21" fromLane="1" toLane="1" via=":J20_18_2" dir="s" state="M"/>
    <connection from="in_s2" to="J20_J10" fromLane="1" toLane="0" via=":J20_21_0" dir="l" state="m"/>
    <connection from="in_s2" to="J20_J10" fromLane="1" toLane="1" via=":J20_21_1" dir="l" state="m"/>
    <connection from="in_s2" to="out_s2" fromLane="1" toLane="1" via=":J20_23_0" dir="t" state="m"/>
    <connection from="in_s3" to="out_e0" fromLane="0" toLane="0" via=":J30_16_0" dir="r" state="M"/>
    <connection from="in_s3" to="out_e0" fromLane="0" toLane="1" via=":J30_16_1" dir="r" state="M"/>
    <connection from="in_s3" to="J30_J31" fromLane="0" toLane="0" via=":J30_18_0" dir="s" state="M"/>
    <connection from="in_s3" to="J30_J31" fromLane="0" toLane="1" via=":J30_18_1" dir="s" state="m"/>
    <connection from="in_s3" to="J30_J31" fromLane="1" toLane="1" via=":J30_18_2" dir="s" state="M"/>
    <connection from="in_s3" to="J30_J20" fromLane="1" toLane="0" via=":J30_21_0" dir="l" state="m"/>
    <connection from="in_s3" to="J30_J20" fromLane="1" toLane="1" via=":J30_21_1" dir="l" state="m"/>
    <connection from="in_s3" to="out_s3" fromLane="1" toLane="1" via=":J30_23_0" dir="t" state="m"/>
    <connection from="in_w0" to="out_s0" fromLane="0" toLane="0" via=":J00_24_0" dir="r" state="m"/>
    <connection from="in_w0" to="out_s0" fromLane="0" toLane="1" via=":J00_24_1" dir="r" state="m"/>
    <connection from="in_w0" to="J00_J10" fromLane="0" toLane="0" via=":J00_26_0" dir="s" state="m"/>
    <connection from="in_w0" to="J00_J10" fromLane="0" toLane="1" via=":J00_26_1" dir="s" state="m"/>
    <connection from="in_w0" to="J00_J10" fromLane="1" toLane="1" via=":J00_26_2" dir="s" state="m"/>
    <connection from="in_w0" to="J00_J01" fromLane="1" toLane="0" via=":J00_29_0" dir="l" state="m"/>
    <connection from="in_w0" to="J00_J01" fromLane="1" toLane="1" via=":J00_29_1" dir="l" state="m"/>
    <connection from="in_w0" to="out_w0" fromLane="1" toLane="1" via=":J00_31_0" dir="t" state="m"/>
    <connection from="in_w1" to="J01_J00" fromLane="0" toLane="0" via=":J01_24_0" dir="r" state="m"/>
    <connection from="in_w1" to="J01_J00" fromLane="0" toLane="1" via=":J01_24_1" dir="r" state="m"/>
    <connection from="in_w1" to="J01_J11" fromLane="0" toLane="0" via=":J01_26_0" dir="s" state="m"/>
    <connection from="in_w1" to="J01_J11" fromLane="0" toLane="1" via=":J01_26_1" dir="s" state="m"/>
    <connection from="in_w1" to="J01_J11" fromLane="1" toLane="1" via=":J01_26_2" dir="s" state="m"/>
    <connection from="in_w1" to="J01_J02" fromLane="1" toLane="0" via=":J01_29_0" dir="l" state="m"/>
    <connection from="in_w1" to="J01_J02" fromLane="1" toLane="1" via=":J01_29_1" dir="l" state="m"/>
    <connection from="in_w1" to="out_w1" fromLane="1" toLane="1" via=":J01_31_0" dir="t" state="m"/>
    <connection from="in_w2" to="J02_J01" fromLane="0" toLane="0" via=":J02_24_0" dir="r" state="m"/>
    <connection from="in_w2" to="J02_J01" fromLane="0" toLane="1" via=":J02_24_1" dir="r" state="m"/>
    <connection from="in_w2" to="J02_J12" fromLane="0" toLane="0" via=":J02_26_0" dir="s" state="m"/>
    <connection from="in_w2" to="J02_J12" fromLane="0" toLane="1" via=":J02_26_1" dir="s" state="m"/>
    <connection from="in_w2" to="J02_J12" fromLane="1" toLane="1" via=":J02_26_2" dir="s" state="m"/>
    <connection from="in_w2" to="J02_J03" fromLane="1" toLane="0" via=":J02_29_0" dir="l" state="m"/>
    <connection from="in_w2" to="J02_J03" fromLane="1" toLane="1" via=":J02_29_1" dir="l" state="m"/>
    <connection from="in_w2" to="out_w2" fromLane="1" toLane="1" via=":J02_31_0" dir="t" state="m"/>
    <connection from="in_w3" to="J03_J02" fromLane="0" toLane="0" via=":J03_24_0" dir="r" state="m"/>
    <connection from="in_w3" to="J03_J02" fromLane="0" toLane="1" via=":J03_24_1" dir="r" state="m"/>
    <connection from="in_w3" to="J03_J13" fromLane="0" toLane="0" via=":J03_26_0" dir="s" state="m"/>
    <connection from="in_w3" to="J03_J13" fromLane="0" toLane="1" via=":J03_26_1" dir="s" state="m"/>
    <connection from="in_w3" to="J03_J13" fromLane="1" toLane="1" via=":J03_26_2" dir="s" state="m"/>
    <connection from="in_w3" to="out_n0" fromLane="1" toLane="0" via=":J03_29_0" dir="l" state="m"/>
    <connection from="in_w3" to="out_n0" fromLane="1" toLane="1" via=":J03_29_1" dir="l" state="m"/>
    <connection from="in_w3" to="out_w3" fromLane="1" toLane="1" via=":J03_31_0" dir="t" state="m"/>

    <connection from=":J00_0" to="out_w0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_0" to="out_w0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J00_2" to="out_s0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_2" to="out_s0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J00_2" to="out_s0" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J00_5" to="J00_J10" fromLane="0" toLane="0" via=":J00_32_0" dir="l" state="m"/>
    <connection from=":J00_32" to="J00_J10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J00_5" to="J00_J10" fromLane="1" toLane="1" via=":J00_33_0" dir="l" state="m"/>
    <connection from=":J00_33" to="J00_J10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J00_7" to="J00_J01" fromLane="0" toLane="1" via=":J00_34_0" dir="t" state="m"/>
    <connection from=":J00_34" to="J00_J01" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J00_8" to="J00_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_8" to="J00_J01" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J00_10" to="out_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_10" to="out_w0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J00_10" to="out_w0" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J00_13" to="out_s0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J00_13" to="out_s0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J00_15" to="J00_J10" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J00_16" to="J00_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_16" to="J00_J10" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J00_18" to="J00_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_18" to="J00_J01" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J00_18" to="J00_J01" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J00_21" to="out_w0" fromLane="0" toLane="0" via=":J00_35_0" dir="l" state="m"/>
    <connection from=":J00_35" to="out_w0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J00_21" to="out_w0" fromLane="1" toLane="1" via=":J00_36_0" dir="l" state="m"/>
    <connection from=":J00_36" to="out_w0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J00_23" to="out_s0" fromLane="0" toLane="1" via=":J00_37_0" dir="t" state="m"/>
    <connection from=":J00_37" to="out_s0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J00_24" to="out_s0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_24" to="out_s0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J00_26" to="J00_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_26" to="J00_J10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J00_26" to="J00_J10" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J00_29" to="J00_J01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J00_29" to="J00_J01" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J00_31" to="out_w0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J01_0" to="out_w1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_0" to="out_w1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J01_2" to="J01_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_2" to="J01_J00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J01_2" to="J01_J00" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J01_5" to="J01_J11" fromLane="0" toLane="0" via=":J01_32_0" dir="l" state="m"/>
    <connection from=":J01_32" to="J01_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_5" to="J01_J11" fromLane="1" toLane="1" via=":J01_33_0" dir="l" state="m"/>
    <connection from=":J01_33" to="J01_J11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_7" to="J01_J02" fromLane="0" toLane="1" via=":J01_34_0" dir="t" state="m"/>
    <connection from=":J01_34" to="J01_J02" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J01_8" to="J01_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_8" to="J01_J02" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J01_10" to="out_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_10" to="out_w1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J01_10" to="out_w1" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J01_13" to="J01_J00" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_13" to="J01_J00" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J01_15" to="J01_J11" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J01_16" to="J01_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_16" to="J01_J11" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J01_18" to="J01_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_18" to="J01_J02" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J01_18" to="J01_J02" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J01_21" to="out_w1" fromLane="0" toLane="0" via=":J01_35_0" dir="l" state="m"/>
    <connection from=":J01_35" to="out_w1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_21" to="out_w1" fromLane="1" toLane="1" via=":J01_36_0" dir="l" state="m"/>
    <connection from=":J01_36" to="out_w1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_23" to="J01_J00" fromLane="0" toLane="1" via=":J01_37_0" dir="t" state="m"/>
    <connection from=":J01_37" to="J01_J00" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J01_24" to="J01_J00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_24" to="J01_J00" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J01_26" to="J01_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_26" to="J01_J11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J01_26" to="J01_J11" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J01_29" to="J01_J02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_29" to="J01_J02" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J01_31" to="out_w1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J02_0" to="out_w2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_0" to="out_w2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J02_2" to="J02_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_2" to="J02_J01" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J02_2" to="J02_J01" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J02_5" to="J02_J12" fromLane="0" toLane="0" via=":J02_32_0" dir="l" state="m"/>
    <connection from=":J02_32" to="J02_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_5" to="J02_J12" fromLane="1" toLane="1" via=":J02_33_0" dir="l" state="m"/>
    <connection from=":J02_33" to="J02_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_7" to="J02_J03" fromLane="0" toLane="1" via=":J02_34_0" dir="t" state="m"/>
    <connection from=":J02_34" to="J02_J03" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J02_8" to="J02_J03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_8" to="J02_J03" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J02_10" to="out_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_10" to="out_w2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J02_10" to="out_w2" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J02_13" to="J02_J01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_13" to="J02_J01" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J02_15" to="J02_J12" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J02_16" to="J02_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_16" to="J02_J12" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J02_18" to="J02_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_18" to="J02_J03" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J02_18" to="J02_J03" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J02_21" to="out_w2" fromLane="0" toLane="0" via=":J02_35_0" dir="l" state="m"/>
    <connection from=":J02_35" to="out_w2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_21" to="out_w2" fromLane="1" toLane="1" via=":J02_36_0" dir="l" state="m"/>
    <connection from=":J02_36" to="out_w2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_23" to="J02_J01" fromLane="0" toLane="1" via=":J02_37_0" dir="t" state="m"/>
    <connection from=":J02_37" to="J02_J01" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J02_24" to="J02_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_24" to="J02_J01" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J02_26" to="J02_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_26" to="J02_J12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J02_26" to="J02_J12" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J02_29" to="J02_J03" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_29" to="J02_J03" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J02_31" to="out_w2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J03_0" to="out_w3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_0" to="out_w3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J03_2" to="J03_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_2" to="J03_J02" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J03_2" to="J03_J02" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J03_5" to="J03_J13" fromLane="0" toLane="0" via=":J03_32_0" dir="l" state="m"/>
    <connection from=":J03_32" to="J03_J13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J03_5" to="J03_J13" fromLane="1" toLane="1" via=":J03_33_0" dir="l" state="m"/>
    <connection from=":J03_33" to="J03_J13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J03_7" to="out_n0" fromLane="0" toLane="1" via=":J03_34_0" dir="t" state="m"/>
    <connection from=":J03_34" to="out_n0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J03_8" to="out_n0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_8" to="out_n0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J03_10" to="out_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_10" to="out_w3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J03_10" to="out_w3" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J03_13" to="J03_J02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J03_13" to="J03_J02" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J03_15" to="J03_J13" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J03_16" to="J03_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_16" to="J03_J13" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J03_18" to="out_n0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_18" to="out_n0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J03_18" to="out_n0" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J03_21" to="out_w3" fromLane="0" toLane="0" via=":J03_35_0" dir="l" state="m"/>
    <connection from=":J03_35" to="out_w3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J03_21" to="out_w3" fromLane="1" toLane="1" via=":J03_36_0" dir="l" state="m"/>
    <connection from=":J03_36" to="out_w3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J03_23" to="J03_J02" fromLane="0" toLane="1" via=":J03_37_0" dir="t" state="m"/>
    <connection from=":J03_37" to="J03_J02" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J03_24" to="J03_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_24" to="J03_J02" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J03_26" to="J03_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_26" to="J03_J13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J03_26" to="J03_J13" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J03_29" to="out_n0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J03_29" to="out_n0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J03_31" to="out_w3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J10_0" to="J10_J00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_0" to="J10_J00" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J10_2" to="out_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_2" to="out_s1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_2" to="out_s1" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J10_5" to="J10_J20" fromLane="0" toLane="0" via=":J10_32_0" dir="l" state="m"/>
    <connection from=":J10_32" to="J10_J20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_5" to="J10_J20" fromLane="1" toLane="1" via=":J10_33_0" dir="l" state="m"/>
    <connection from=":J10_33" to="J10_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_7" to="J10_J11" fromLane="0" toLane="1" via=":J10_34_0" dir="t" state="m"/>
    <connection from=":J10_34" to="J10_J11" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J10_8" to="J10_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_8" to="J10_J11" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J10_10" to="J10_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_10" to="J10_J00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_10" to="J10_J00" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J10_13" to="out_s1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_13" to="out_s1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J10_15" to="J10_J20" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J10_16" to="J10_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_16" to="J10_J20" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J10_18" to="J10_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_18" to="J10_J11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_18" to="J10_J11" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J10_21" to="J10_J00" fromLane="0" toLane="0" via=":J10_35_0" dir="l" state="m"/>
    <connection from=":J10_35" to="J10_J00" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_21" to="J10_J00" fromLane="1" toLane="1" via=":J10_36_0" dir="l" state="m"/>
    <connection from=":J10_36" to="J10_J00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_23" to="out_s1" fromLane="0" toLane="1" via=":J10_37_0" dir="t" state="m"/>
    <connection from=":J10_37" to="out_s1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J10_24" to="out_s1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_24" to="out_s1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J10_26" to="J10_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_26" to="J10_J20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_26" to="J10_J20" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J10_29" to="J10_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_29" to="J10_J11" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J10_31" to="J10_J00" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J11_0" to="J11_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_0" to="J11_J01" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J11_2" to="J11_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_2" to="J11_J10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J11_2" to="J11_J10" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J11_5" to="J11_J21" fromLane="0" toLane="0" via=":J11_32_0" dir="l" state="m"/>
    <connection from=":J11_32" to="J11_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_5" to="J11_J21" fromLane="1" toLane="1" via=":J11_33_0" dir="l" state="m"/>
    <connection from=":J11_33" to="J11_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_7" to="J11_J12" fromLane="0" toLane="1" via=":J11_34_0" dir="t" state="m"/>
    <connection from=":J11_34" to="J11_J12" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J11_8" to="J11_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_8" to="J11_J12" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J11_10" to="J11_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_10" to="J11_J01" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J11_10" to="J11_J01" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J11_13" to="J11_J10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_13" to="J11_J10" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J11_15" to="J11_J21" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J11_16" to="J11_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_16" to="J11_J21" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J11_18" to="J11_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_18" to="J11_J12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J11_18" to="J11_J12" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J11_21" to="J11_J01" fromLane="0" toLane="0" via=":J11_35_0" dir="l" state="m"/>
    <connection from=":J11_35" to="J11_J01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_21" to="J11_J01" fromLane="1" toLane="1" via=":J11_36_0" dir="l" state="m"/>
    <connection from=":J11_36" to="J11_J01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_23" to="J11_J10" fromLane="0" toLane="1" via=":J11_37_0" dir="t" state="m"/>
    <connection from=":J11_37" to="J11_J10" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J11_24" to="J11_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_24" to="J11_J10" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J11_26" to="J11_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_26" to="J11_J21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J11_26" to="J11_J21" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J11_29" to="J11_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_29" to="J11_J12" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J11_31" to="J11_J01" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J12_0" to="J12_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_0" to="J12_J02" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J12_2" to="J12_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_2" to="J12_J11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_2" to="J12_J11" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J12_5" to="J12_J22" fromLane="0" toLane="0" via=":J12_32_0" dir="l" state="m"/>
    <connection from=":J12_32" to="J12_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_5" to="J12_J22" fromLane="1" toLane="1" via=":J12_33_0" dir="l" state="m"/>
    <connection from=":J12_33" to="J12_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_7" to="J12_J13" fromLane="0" toLane="1" via=":J12_34_0" dir="t" state="m"/>
    <connection from=":J12_34" to="J12_J13" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J12_8" to="J12_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_8" to="J12_J13" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J12_10" to="J12_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_10" to="J12_J02" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_10" to="J12_J02" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J12_13" to="J12_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_13" to="J12_J11" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J12_15" to="J12_J22" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J12_16" to="J12_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_16" to="J12_J22" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J12_18" to="J12_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_18" to="J12_J13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_18" to="J12_J13" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J12_21" to="J12_J02" fromLane="0" toLane="0" via=":J12_35_0" dir="l" state="m"/>
    <connection from=":J12_35" to="J12_J02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_21" to="J12_J02" fromLane="1" toLane="1" via=":J12_36_0" dir="l" state="m"/>
    <connection from=":J12_36" to="J12_J02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_23" to="J12_J11" fromLane="0" toLane="1" via=":J12_37_0" dir="t" state="m"/>
    <connection from=":J12_37" to="J12_J11" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J12_24" to="J12_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_24" to="J12_J11" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J12_26" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_26" to="J12_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_26" to="J12_J22" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J12_29" to="J12_J13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_29" to="J12_J13" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J12_31" to="J12_J02" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J13_0" to="J13_J03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_0" to="J13_J03" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J13_2" to="J13_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_2" to="J13_J12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J13_2" to="J13_J12" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J13_5" to="J13_J23" fromLane="0" toLane="0" via=":J13_32_0" dir="l" state="m"/>
    <connection from=":J13_32" to="J13_J23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_5" to="J13_J23" fromLane="1" toLane="1" via=":J13_33_0" dir="l" state="m"/>
    <connection from=":J13_33" to="J13_J23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_7" to="out_n1" fromLane="0" toLane="1" via=":J13_34_0" dir="t" state="m"/>
    <connection from=":J13_34" to="out_n1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J13_8" to="out_n1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_8" to="out_n1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J13_10" to="J13_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_10" to="J13_J03" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J13_10" to="J13_J03" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J13_13" to="J13_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_13" to="J13_J12" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J13_15" to="J13_J23" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J13_16" to="J13_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_16" to="J13_J23" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J13_18" to="out_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_18" to="out_n1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J13_18" to="out_n1" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J13_21" to="J13_J03" fromLane="0" toLane="0" via=":J13_35_0" dir="l" state="m"/>
    <connection from=":J13_35" to="J13_J03" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_21" to="J13_J03" fromLane="1" toLane="1" via=":J13_36_0" dir="l" state="m"/>
    <connection from=":J13_36" to="J13_J03" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_23" to="J13_J12" fromLane="0" toLane="1" via=":J13_37_0" dir="t" state="m"/>
    <connection from=":J13_37" to="J13_J12" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J13_24" to="J13_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_24" to="J13_J12" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J13_26" to="J13_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_26" to="J13_J23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J13_26" to="J13_J23" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J13_29" to="out_n1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_29" to="out_n1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J13_31" to="J13_J03" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J20_0" to="J20_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_0" to="J20_J10" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J20_2" to="out_s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_2" to="out_s2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_2" to="out_s2" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J20_5" to="J20_J30" fromLane="0" toLane="0" via=":J20_32_0" dir="l" state="m"/>
    <connection from=":J20_32" to="J20_J30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_5" to="J20_J30" fromLane="1" toLane="1" via=":J20_33_0" dir="l" state="m"/>
    <connection from=":J20_33" to="J20_J30" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_7" to="J20_J21" fromLane="0" toLane="1" via=":J20_34_0" dir="t" state="m"/>
    <connection from=":J20_34" to="J20_J21" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J20_8" to="J20_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_8" to="J20_J21" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J20_10" to="J20_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_10" to="J20_J10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_10" to="J20_J10" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J20_13" to="out_s2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_13" to="out_s2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J20_15" to="J20_J30" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J20_16" to="J20_J30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_16" to="J20_J30" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J20_18" to="J20_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_18" to="J20_J21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_18" to="J20_J21" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J20_21" to="J20_J10" fromLane="0" toLane="0" via=":J20_35_0" dir="l" state="m"/>
    <connection from=":J20_35" to="J20_J10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_21" to="J20_J10" fromLane="1" toLane="1" via=":J20_36_0" dir="l" state="m"/>
    <connection from=":J20_36" to="J20_J10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_23" to="out_s2" fromLane="0" toLane="1" via=":J20_37_0" dir="t" state="m"/>
    <connection from=":J20_37" to="out_s2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J20_24" to="out_s2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_24" to="out_s2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J20_26" to="J20_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_26" to="J20_J30" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_26" to="J20_J30" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J20_29" to="J20_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_29" to="J20_J21" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J20_31" to="J20_J10" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J21_0" to="J21_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_0" to="J21_J11" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J21_2" to="J21_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_2" to="J21_J20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J21_2" to="J21_J20" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J21_5" to="J21_J31" fromLane="0" toLane="0" via=":J21_32_0" dir="l" state="m"/>
    <connection from=":J21_32" to="J21_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_5" to="J21_J31" fromLane="1" toLane="1" via=":J21_33_0" dir="l" state="m"/>
    <connection from=":J21_33" to="J21_J31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_7" to="J21_J22" fromLane="0" toLane="1" via=":J21_34_0" dir="t" state="m"/>
    <connection from=":J21_34" to="J21_J22" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J21_8" to="J21_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_8" to="J21_J22" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J21_10" to="J21_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_10" to="J21_J11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J21_10" to="J21_J11" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J21_13" to="J21_J20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_13" to="J21_J20" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J21_15" to="J21_J31" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J21_16" to="J21_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_16" to="J21_J31" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J21_18" to="J21_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_18" to="J21_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J21_18" to="J21_J22" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J21_21" to="J21_J11" fromLane="0" toLane="0" via=":J21_35_0" dir="l" state="m"/>
    <connection from=":J21_35" to="J21_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_21" to="J21_J11" fromLane="1" toLane="1" via=":J21_36_0" dir="l" state="m"/>
    <connection from=":J21_36" to="J21_J11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_23" to="J21_J20" fromLane="0" toLane="1" via=":J21_37_0" dir="t" state="m"/>
    <connection from=":J21_37" to="J21_J20" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J21_24" to="J21_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_24" to="J21_J20" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J21_26" to="J21_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_26" to="J21_J31" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J21_26" to="J21_J31" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J21_29" to="J21_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_29" to="J21_J22" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J21_31" to="J21_J11" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J22_0" to="J22_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_0" to="J22_J12" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J22_2" to="J22_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_2" to="J22_J21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J22_2" to="J22_J21" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J22_5" to="J22_J32" fromLane="0" toLane="0" via=":J22_32_0" dir="l" state="m"/>
    <connection from=":J22_32" to="J22_J32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_5" to="J22_J32" fromLane="1" toLane="1" via=":J22_33_0" dir="l" state="m"/>
    <connection from=":J22_33" to="J22_J32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_7" to="J22_J23" fromLane="0" toLane="1" via=":J22_34_0" dir="t" state="m"/>
    <connection from=":J22_34" to="J22_J23" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J22_8" to="J22_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_8" to="J22_J23" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J22_10" to="J22_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_10" to="J22_J12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J22_10" to="J22_J12" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J22_13" to="J22_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_13" to="J22_J21" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J22_15" to="J22_J32" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J22_16" to="J22_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_16" to="J22_J32" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J22_18" to="J22_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_18" to="J22_J23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J22_18" to="J22_J23" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J22_21" to="J22_J12" fromLane="0" toLane="0" via=":J22_35_0" dir="l" state="m"/>
    <connection from=":J22_35" to="J22_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_21" to="J22_J12" fromLane="1" toLane="1" via=":J22_36_0" dir="l" state="m"/>
    <connection from=":J22_36" to="J22_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_23" to="J22_J21" fromLane="0" toLane="1" via=":J22_37_0" dir="t" state="m"/>
    <connection from=":J22_37" to="J22_J21" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J22_24" to="J22_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_24" to="J22_J21" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J22_26" to="J22_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_26" to="J22_J32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J22_26" to="J22_J32" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J22_29" to="J22_J23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_29" to="J22_J23" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J22_31" to="J22_J12" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J23_0" to="J23_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_0" to="J23_J13" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J23_2" to="J23_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_2" to="J23_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J23_2" to="J23_J22" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J23_5" to="J23_J33" fromLane="0" toLane="0" via=":J23_32_0" dir="l" state="m"/>
    <connection from=":J23_32" to="J23_J33" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J23_5" to="J23_J33" fromLane="1" toLane="1" via=":J23_33_0" dir="l" state="m"/>
    <connection from=":J23_33" to="J23_J33" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_7" to="out_n2" fromLane="0" toLane="1" via=":J23_34_0" dir="t" state="m"/>
    <connection from=":J23_34" to="out_n2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J23_8" to="out_n2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_8" to="out_n2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J23_10" to="J23_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_10" to="J23_J13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J23_10" to="J23_J13" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J23_13" to="J23_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J23_13" to="J23_J22" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J23_15" to="J23_J33" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J23_16" to="J23_J33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_16" to="J23_J33" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J23_18" to="out_n2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_18" to="out_n2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J23_18" to="out_n2" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J23_21" to="J23_J13" fromLane="0" toLane="0" via=":J23_35_0" dir="l" state="m"/>
    <connection from=":J23_35" to="J23_J13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J23_21" to="J23_J13" fromLane="1" toLane="1" via=":J23_36_0" dir="l" state="m"/>
    <connection from=":J23_36" to="J23_J13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_23" to="J23_J22" fromLane="0" toLane="1" via=":J23_37_0" dir="t" state="m"/>
    <connection from=":J23_37" to="J23_J22" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J23_24" to="J23_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_24" to="J23_J22" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J23_26" to="J23_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_26" to="J23_J33" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J23_26" to="J23_J33" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J23_29" to="out_n2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J23_29" to="out_n2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J23_31" to="J23_J13" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J30_0" to="J30_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_0" to="J30_J20" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J30_2" to="out_s3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_2" to="out_s3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J30_2" to="out_s3" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J30_5" to="out_e0" fromLane="0" toLane="0" via=":J30_32_0" dir="l" state="m"/>
    <connection from=":J30_32" to="out_e0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J30_5" to="out_e0" fromLane="1" toLane="1" via=":J30_33_0" dir="l" state="m"/>
    <connection from=":J30_33" to="out_e0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J30_7" to="J30_J31" fromLane="0" toLane="1" via=":J30_34_0" dir="t" state="m"/>
    <connection from=":J30_34" to="J30_J31" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J30_8" to="J30_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_8" to="J30_J31" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J30_10" to="J30_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_10" to="J30_J20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J30_10" to="J30_J20" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J30_13" to="out_s3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J30_13" to="out_s3" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J30_15" to="out_e0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J30_16" to="out_e0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_16" to="out_e0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J30_18" to="J30_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_18" to="J30_J31" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J30_18" to="J30_J31" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J30_21" to="J30_J20" fromLane="0" toLane="0" via=":J30_35_0" dir="l" state="m"/>
    <connection from=":J30_35" to="J30_J20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J30_21" to="J30_J20" fromLane="1" toLane="1" via=":J30_36_0" dir="l" state="m"/>
    <connection from=":J30_36" to="J30_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J30_23" to="out_s3" fromLane="0" toLane="1" via=":J30_37_0" dir="t" state="m"/>
    <connection from=":J30_37" to="out_s3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J30_24" to="out_s3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_24" to="out_s3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J30_26" to="out_e0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_26" to="out_e0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J30_26" to="out_e0" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J30_29" to="J30_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J30_29" to="J30_J31" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J30_31" to="J30_J20" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J31_0" to="J31_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_0" to="J31_J21" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J31_2" to="J31_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_2" to="J31_J30" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J31_2" to="J31_J30" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J31_5" to="out_e1" fromLane="0" toLane="0" via=":J31_32_0" dir="l" state="m"/>
    <connection from=":J31_32" to="out_e1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_5" to="out_e1" fromLane="1" toLane="1" via=":J31_33_0" dir="l" state="m"/>
    <connection from=":J31_33" to="out_e1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J31_7" to="J31_J32" fromLane="0" toLane="1" via=":J31_34_0" dir="t" state="m"/>
    <connection from=":J31_34" to="J31_J32" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J31_8" to="J31_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_8" to="J31_J32" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J31_10" to="J31_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_10" to="J31_J21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J31_10" to="J31_J21" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J31_13" to="J31_J30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_13" to="J31_J30" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J31_15" to="out_e1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J31_16" to="out_e1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_16" to="out_e1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J31_18" to="J31_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_18" to="J31_J32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J31_18" to="J31_J32" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J31_21" to="J31_J21" fromLane="0" toLane="0" via=":J31_35_0" dir="l" state="m"/>
    <connection from=":J31_35" to="J31_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_21" to="J31_J21" fromLane="1" toLane="1" via=":J31_36_0" dir="l" state="m"/>
    <connection from=":J31_36" to="J31_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J31_23" to="J31_J30" fromLane="0" toLane="1" via=":J31_37_0" dir="t" state="m"/>
    <connection from=":J31_37" to="J31_J30" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J31_24" to="J31_J30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_24" to="J31_J30" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J31_26" to="out_e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_26" to="out_e1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J31_26" to="out_e1" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J31_29" to="J31_J32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_29" to="J31_J32" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J31_31" to="J31_J21" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J32_0" to="J32_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_0" to="J32_J22" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J32_2" to="J32_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_2" to="J32_J31" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J32_2" to="J32_J31" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J32_5" to="out_e2" fromLane="0" toLane="0" via=":J32_32_0" dir="l" state="m"/>
    <connection from=":J32_32" to="out_e2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_5" to="out_e2" fromLane="1" toLane="1" via=":J32_33_0" dir="l" state="m"/>
    <connection from=":J32_33" to="out_e2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J32_7" to="J32_J33" fromLane="0" toLane="1" via=":J32_34_0" dir="t" state="m"/>
    <connection from=":J32_34" to="J32_J33" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J32_8" to="J32_J33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_8" to="J32_J33" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J32_10" to="J32_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_10" to="J32_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J32_10" to="J32_J22" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J32_13" to="J32_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_13" to="J32_J31" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J32_15" to="out_e2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J32_16" to="out_e2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_16" to="out_e2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J32_18" to="J32_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_18" to="J32_J33" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J32_18" to="J32_J33" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J32_21" to="J32_J22" fromLane="0" toLane="0" via=":J32_35_0" dir="l" state="m"/>
    <connection from=":J32_35" to="J32_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_21" to="J32_J22" fromLane="1" toLane="1" via=":J32_36_0" dir="l" state="m"/>
    <connection from=":J32_36" to="J32_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J32_23" to="J32_J31" fromLane="0" toLane="1" via=":J32_37_0" dir="t" state="m"/>
    <connection from=":J32_37" to="J32_J31" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J32_24" to="J32_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_24" to="J32_J31" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J32_26" to="out_e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_26" to="out_e2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J32_26" to="out_e2" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J32_29" to="J32_J33" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_29" to="J32_J33" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J32_31" to="J32_J22" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J33_0" to="J33_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_0" to="J33_J23" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J33_2" to="J33_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_2" to="J33_J32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J33_2" to="J33_J32" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J33_5" to="out_e3" fromLane="0" toLane="0" via=":J33_32_0" dir="l" state="m"/>
    <connection from=":J33_32" to="out_e3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J33_5" to="out_e3" fromLane="1" toLane="1" via=":J33_33_0" dir="l" state="m"/>
    <connection from=":J33_33" to="out_e3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J33_7" to="out_n3" fromLane="0" toLane="1" via=":J33_34_0" dir="t" state="m"/>
    <connection from=":J33_34" to="out_n3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J33_8" to="out_n3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_8" to="out_n3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J33_10" to="J33_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_10" to="J33_J23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J33_10" to="J33_J23" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J33_13" to="J33_J32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J33_13" to="J33_J32" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J33_15" to="out_e3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J33_16" to="out_e3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_16" to="out_e3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J33_18" to="out_n3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_18" to="out_n3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J33_18" to="out_n3" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J33_21" to="J33_J23" fromLane="0" toLane="0" via=":J33_35_0" dir="l" state="m"/>
    <connection from=":J33_35" to="J33_J23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J33_21" to="J33_J23" fromLane="1" toLane="1" via=":J33_36_0" dir="l" state="m"/>
    <connection from=":J33_36" to="J33_J23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J33_23" to="J33_J32" fromLane="0" toLane="1" via=":J33_37_0" dir="t" state="m"/>
    <connection from=":J33_37" to="J33_J32" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":J33_24" to="J33_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_24" to="J33_J32" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":J33_26" to="out_e3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_26" to="out_e3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J33_26" to="out_e3" fromLane="2" toLane="1" dir="s" state="M"/>
    <connection from=":J33_29" to="out_n3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J33_29" to="out_n3" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":J33_31" to="J33_J23" fromLane="0" toLane="1" dir="t" state="M"/>

</net>
