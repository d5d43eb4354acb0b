<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="C" x="0.00" y="0.00" type="priority" radius="10"/>
    <node id="N" x="0.00" y="77.00" type="dead_end" fringe="outer"/>
    <node id="E" x="77.00" y="0.00" type="dead_end" fringe="outer"/>
    <node id="S" x="0.00" y="-77.00" type="dead_end" fringe="outer"/>
    <node id="W" x="-77.00" y="0.00" type="dead_end" fringe="outer"/>
</nodes>
