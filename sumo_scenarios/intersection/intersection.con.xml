<?xml version="1.0" encoding="UTF-8"?>
<connections>
    <!-- every incoming lane connects to every outgoing edge: right, straight, left and U-turn; U-turns end in the inner lane 1 (a U-turn into the outer lane leaves the road at its end) -->
    <connection from="in_n" to="out_n" fromLane="0" toLane="1"/>
    <connection from="in_n" to="out_e" fromLane="0" toLane="0"/>
    <connection from="in_n" to="out_s" fromLane="0" toLane="0"/>
    <connection from="in_n" to="out_w" fromLane="0" toLane="0"/>
    <connection from="in_n" to="out_n" fromLane="1" toLane="1"/>
    <connection from="in_n" to="out_e" fromLane="1" toLane="1"/>
    <connection from="in_n" to="out_s" fromLane="1" toLane="1"/>
    <connection from="in_n" to="out_w" fromLane="1" toLane="1"/>
    <connection from="in_e" to="out_n" fromLane="0" toLane="0"/>
    <connection from="in_e" to="out_e" fromLane="0" toLane="1"/>
    <connection from="in_e" to="out_s" fromLane="0" toLane="0"/>
    <connection from="in_e" to="out_w" fromLane="0" toLane="0"/>
    <connection from="in_e" to="out_n" fromLane="1" toLane="1"/>
    <connection from="in_e" to="out_e" fromLane="1" toLane="1"/>
    <connection from="in_e" to="out_s" fromLane="1" toLane="1"/>
    <connection from="in_e" to="out_w" fromLane="1" toLane="1"/>
    <connection from="in_s" to="out_n" fromLane="0" toLane="0"/>
    <connection from="in_s" to="out_e" fromLane="0" toLane="0"/>
    <connection from="in_s" to="out_s" fromLane="0" toLane="1"/>
    <connection from="in_s" to="out_w" fromLane="0" toLane="0"/>
    <connection from="in_s" to="out_n" fromLane="1" toLane="1"/>
    <connection from="in_s" to="out_e" fromLane="1" toLane="1"/>
    <connection from="in_s" to="out_s" fromLane="1" toLane="1"/>
    <connection from="in_s" to="out_w" fromLane="1" toLane="1"/>
    <connection from="in_w" to="out_n" fromLane="0" toLane="0"/>
    <connection from="in_w" to="out_e" fromLane="0" toLane="0"/>
    <connection from="in_w" to="out_s" fromLane="0" toLane="0"/>
    <connection from="in_w" to="out_w" fromLane="0" toLane="1"/>
    <connection from="in_w" to="out_n" fromLane="1" toLane="1"/>
    <connection from="in_w" to="out_e" fromLane="1" toLane="1"/>
    <connection from="in_w" to="out_s" fromLane="1" toLane="1"/>
    <connection from="in_w" to="out_w" fromLane="1" toLane="1"/>
</connections>
