<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="in_e" from="E" to="rE" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="1"/>
    <edge id="out_e" from="rE" to="E" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="1"/>
    <edge id="in_n" from="N" to="rN" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="1"/>
    <edge id="out_n" from="rN" to="N" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="1"/>
    <edge id="in_w" from="W" to="rW" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="1"/>
    <edge id="out_w" from="rW" to="W" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="1"/>
    <edge id="in_s" from="S" to="rS" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="1"/>
    <edge id="out_s" from="rS" to="S" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="1"/>
    <edge id="ring_en" from="rE" to="rN" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="2" shape="30.00,0.00 29.74,3.92 28.98,7.76 27.72,11.48 25.98,15.00 23.80,18.26 21.21,21.21 18.26,23.80 15.00,25.98 11.48,27.72 7.76,28.98 3.92,29.74 0.00,30.00"/>
    <edge id="ring_nw" from="rN" to="rW" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="2" shape="0.00,30.00 -3.92,29.74 -7.76,28.98 -11.48,27.72 -15.00,25.98 -18.26,23.80 -21.21,21.21 -23.80,18.26 -25.98,15.00 -27.72,11.48 -28.98,7.76 -29.74,3.92 -30.00,0.00"/>
    <edge id="ring_ws" from="rW" to="rS" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="2" shape="-30.00,0.00 -29.74,-3.92 -28.98,-7.76 -27.72,-11.48 -25.98,-15.00 -23.80,-18.26 -21.21,-21.21 -18.26,-23.80 -15.00,-25.98 -11.48,-27.72 -7.76,-28.98 -3.92,-29.74 -0.00,-30.00"/>
    <edge id="ring_se" from="rS" to="rE" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="2" shape="-0.00,-30.00 3.92,-29.74 7.76,-28.98 11.48,-27.72 15.00,-25.98 18.26,-23.80 21.21,-21.21 23.80,-18.26 25.98,-15.00 27.72,-11.48 28.98,-7.76 29.74,-3.92 30.00,-0.00"/>
    <roundabout nodes="rE rN rW rS" edges="ring_en ring_nw ring_ws ring_se"/>
</edges>
