<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="0.00" y="0.00" type="priority"/>
    <node id="J01" x="0.00" y="100.00" type="priority"/>
    <node id="J02" x="0.00" y="200.00" type="priority"/>
    <node id="J03" x="0.00" y="300.00" type="priority"/>
    <node id="J10" x="100.00" y="0.00" type="priority"/>
    <node id="J11" x="100.00" y="100.00" type="priority"/>
    <node id="J12" x="100.00" y="200.00" type="priority"/>
    <node id="J13" x="100.00" y="300.00" type="priority"/>
    <node id="J20" x="200.00" y="0.00" type="priority"/>
    <node id="J21" x="200.00" y="100.00" type="priority"/>
    <node id="J22" x="200.00" y="200.00" type="priority"/>
    <node id="J23" x="200.00" y="300.00" type="priority"/>
    <node id="J30" x="300.00" y="0.00" type="priority"/>
    <node id="J31" x="300.00" y="100.00" type="priority"/>
    <node id="J32" x="300.00" y="200.00" type="priority"/>
    <node id="J33" x="300.00" y="300.00" type="priority"/>
    <node id="N0" x="0.00" y="371.00" type="dead_end" fringe="outer"/>
    <node id="S0" x="0.00" y="-71.00" type="dead_end" fringe="outer"/>
    <node id="W0" x="-71.00" y="0.00" type="dead_end" fringe="outer"/>
    <node id="E0" x="371.00" y="0.00" type="dead_end" fringe="outer"/>
    <node id="N1" x="100.00" y="371.00" type="dead_end" fringe="outer"/>
    <node id="S1" x="100.00" y="-71.00" type="dead_end" fringe="outer"/>
    <node id="W1" x="-71.00" y="100.00" type="dead_end" fringe="outer"/>
    <node id="E1" x="371.00" y="100.00" type="dead_end" fringe="outer"/>
    <node id="N2" x="200.00" y="371.00" type="dead_end" fringe="outer"/>
    <node id="S2" x="200.00" y="-71.00" type="dead_end" fringe="outer"/>
    <node id="W2" x="-71.00" y="200.00" type="dead_end" fringe="outer"/>
    <node id="E2" x="371.00" y="200.00" type="dead_end" fringe="outer"/>
    <node id="N3" x="300.00" y="371.00" type="dead_end" fringe="outer"/>
    <node id="S3" x="300.00" y="-71.00" type="dead_end" fringe="outer"/>
    <node id="W3" x="-71.00" y="300.00" type="dead_end" fringe="outer"/>
    <node id="E3" x="371.00" y="300.00" type="dead_end" fringe="outer"/>
</nodes>
