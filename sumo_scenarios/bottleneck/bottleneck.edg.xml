<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="in_w" from="W" to="A" numLanes="4" speed="22.22" width="3.5" allow="passenger"/>
    <edge id="out_w" from="A" to="W" numLanes="4" speed="22.22" width="3.5" allow="passenger"/>
    <edge id="neck_e" from="A" to="B" numLanes="1" speed="22.22" width="3.5" allow="passenger"/>
    <edge id="neck_w" from="B" to="A" numLanes="1" speed="22.22" width="3.5" allow="passenger"/>
    <edge id="out_e" from="B" to="E" numLanes="4" speed="22.22" width="3.5" allow="passenger"/>
    <edge id="in_e" from="E" to="B" numLanes="4" speed="22.22" width="3.5" allow="passenger"/>
</edges>
