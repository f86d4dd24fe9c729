<?xml version="1.0" encoding="UTF-8"?>
<connections>
    <connection from="185" to="201" fromLane="0" toLane="0"/>
    <connection from="190" to="213" fromLane="0" toLane="0"/>
    <connection from="190" to="216" fromLane="0" toLane="0"/>
    <connection from="228" to="191" fromLane="0" toLane="0"/>
    <connection from="207" to="192" fromLane="0" toLane="0"/>
    <connection from="231" to="192" fromLane="0" toLane="0"/>
    <connection from="193" to="219" fromLane="0" toLane="0"/>
    <connection from="194" to="222" fromLane="0" toLane="0"/>
    <connection from="194" to="225" fromLane="0" toLane="0"/>
    <connection from="201" to="195" fromLane="0" toLane="0"/>
    <connection from="204" to="196" fromLane="0" toLane="0"/>
    <connection from="216" to="196" fromLane="0" toLane="0"/>
    <connection from="197" to="228" fromLane="0" toLane="0"/>
    <connection from="198" to="231" fromLane="0" toLane="0"/>
    <connection from="198" to="234" fromLane="0" toLane="0"/>
    <connection from="210" to="199" fromLane="0" toLane="0"/>
    <connection from="186" to="204" fromLane="0" toLane="0"/>
    <connection from="186" to="207" fromLane="0" toLane="0"/>
    <connection from="213" to="200" fromLane="0" toLane="0"/>
    <connection from="225" to="200" fromLane="0" toLane="0"/>
    <connection from="219" to="187" fromLane="0" toLane="0"/>
    <connection from="222" to="188" fromLane="0" toLane="0"/>
    <connection from="234" to="188" fromLane="0" toLane="0"/>
    <connection from="189" to="210" fromLane="0" toLane="0"/>
    <connection from="187"/>
    <connection from="188"/>
    <connection from="191"/>
    <connection from="192"/>
    <connection from="195"/>
    <connection from="196"/>
    <connection from="199"/>
    <connection from="200"/>
</connections>
