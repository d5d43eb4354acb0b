<?xml version="1.0" encoding="UTF-8"?>
<connections>
    <!-- entry lane i -> ring lane i; ring lane i -> next ring lane i and exit lane i, so every entry lane reaches every exit (U-turn = full lap) -->
    <connection from="in_e" to="ring_en" fromLane="0" toLane="0"/>
    <connection from="ring_se" to="ring_en" fromLane="0" toLane="0"/>
    <connection from="ring_se" to="out_e" fromLane="0" toLane="0"/>
    <connection from="in_e" to="ring_en" fromLane="1" toLane="1"/>
    <connection from="ring_se" to="ring_en" fromLane="1" toLane="1"/>
    <connection from="ring_se" to="out_e" fromLane="1" toLane="1"/>
    <connection from="in_n" to="ring_nw" fromLane="0" toLane="0"/>
    <connection from="ring_en" to="ring_nw" fromLane="0" toLane="0"/>
    <connection from="ring_en" to="out_n" fromLane="0" toLane="0"/>
    <connection from="in_n" to="ring_nw" fromLane="1" toLane="1"/>
    <connection from="ring_en" to="ring_nw" fromLane="1" toLane="1"/>
    <connection from="ring_en" to="out_n" fromLane="1" toLane="1"/>
    <connection from="in_w" to="ring_ws" fromLane="0" toLane="0"/>
    <connection from="ring_nw" to="ring_ws" fromLane="0" toLane="0"/>
    <connection from="ring_nw" to="out_w" fromLane="0" toLane="0"/>
    <connection from="in_w" to="ring_ws" fromLane="1" toLane="1"/>
    <connection from="ring_nw" to="ring_ws" fromLane="1" toLane="1"/>
    <connection from="ring_nw" to="out_w" fromLane="1" toLane="1"/>
    <connection from="in_s" to="ring_se" fromLane="0" toLane="0"/>
    <connection from="ring_ws" to="ring_se" fromLane="0" toLane="0"/>
    <connection from="ring_ws" to="out_s" fromLane="0" toLane="0"/>
    <connection from="in_s" to="ring_se" fromLane="1" toLane="1"/>
    <connection from="ring_ws" to="ring_se" fromLane="1" toLane="1"/>
    <connection from="ring_ws" to="out_s" fromLane="1" toLane="1"/>
</connections>
