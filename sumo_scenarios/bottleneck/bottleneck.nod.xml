<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="W" x="0.00" y="0.00" type="dead_end" fringe="outer"/>
    <node id="A" x="70.00" y="0.00" type="priority" shape="60.00,-14.00 80.00,-3.50 80.00,3.50 60.00,14.00"/>
    <node id="B" x="110.00" y="0.00" type="priority" shape="120.00,-14.00 100.00,-3.50 100.00,3.50 120.00,14.00"/>
    <node id="E" x="180.00" y="0.00" type="dead_end" fringe="outer"/>
</nodes>
