<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="rE" x="30.00" y="0.00" type="priority"/>
    <node id="E" x="100.00" y="0.00" type="dead_end" fringe="outer"/>
    <node id="rN" x="0.00" y="30.00" type="priority"/>
    <node id="N" x="0.00" y="100.00" type="dead_end" fringe="outer"/>
    <node id="rW" x="-30.00" y="0.00" type="priority"/>
    <node id="W" x="-100.00" y="0.00" type="dead_end" fringe="outer"/>
    <node id="rS" x="-0.00" y="-30.00" type="priority"/>
    <node id="S" x="-0.00" y="-100.00" type="dead_end" fringe="outer"/>
</nodes>
