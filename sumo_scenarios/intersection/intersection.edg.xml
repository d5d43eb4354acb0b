<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="in_n" from="N" to="C" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="1"/>
    <edge id="out_n" from="C" to="N" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="1"/>
    <edge id="in_e" from="E" to="C" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="1"/>
    <edge id="out_e" from="C" to="E" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="1"/>
    <edge id="in_s" from="S" to="C" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="1"/>
    <edge id="out_s" from="C" to="S" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="1"/>
    <edge id="in_w" from="W" to="C" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="1"/>
    <edge id="out_w" from="C" to="W" numLanes="2" speed="22.22" width="3.5" allow="passenger" priority="1"/>
</edges>
