<?xml version="1.0" encoding="UTF-8"?>
<connections>
    <!-- all 4 lanes merge into the neck lane; the neck lane fans out to all 4 lanes; no U-turns -->
    <connection from="in_w" to="neck_e" fromLane="0" toLane="0"/>
    <connection from="in_e" to="neck_w" fromLane="0" toLane="0"/>
    <connection from="in_w" to="neck_e" fromLane="1" toLane="0"/>
    <connection from="in_e" to="neck_w" fromLane="1" toLane="0"/>
    <connection from="in_w" to="neck_e" fromLane="2" toLane="0"/>
    <connection from="in_e" to="neck_w" fromLane="2" toLane="0"/>
    <connection from="in_w" to="neck_e" fromLane="3" toLane="0"/>
    <connection from="in_e" to="neck_w" fromLane="3" toLane="0"/>
    <connection from="neck_e" to="out_e" fromLane="0" toLane="0"/>
    <connection from="neck_w" to="out_w" fromLane="0" toLane="0"/>
    <connection from="neck_e" to="out_e" fromLane="0" toLane="1"/>
    <connection from="neck_w" to="out_w" fromLane="0" toLane="1"/>
    <connection from="neck_e" to="out_e" fromLane="0" toLane="2"/>
    <connection from="neck_w" to="out_w" fromLane="0" toLane="2"/>
    <connection from="neck_e" to="out_e" fromLane="0" toLane="3"/>
    <connection from="neck_w" to="out_w" fromLane="0" toLane="3"/>
</connections>
