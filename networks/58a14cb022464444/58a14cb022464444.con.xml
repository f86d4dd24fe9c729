<?xml version="1.0" encoding="UTF-8"?>
<connections>
    <connection from="180" to="192" fromLane="0" toLane="0"/>
    <connection from="198" to="185" fromLane="0" toLane="0"/>
    <connection from="216" to="185" fromLane="0" toLane="0"/>
    <connection from="186" to="207" fromLane="0" toLane="0"/>
    <connection from="187" to="210" fromLane="0" toLane="0"/>
    <connection from="187" to="213" fromLane="0" toLane="0"/>
    <connection from="192" to="188" fromLane="0" toLane="0"/>
    <connection from="195" to="189" fromLane="0" toLane="0"/>
    <connection from="204" to="189" fromLane="0" toLane="0"/>
    <connection from="190" to="216" fromLane="0" toLane="0"/>
    <connection from="190" to="219" fromLane="0" toLane="0"/>
    <connection from="201" to="191" fromLane="0" toLane="0"/>
    <connection from="213" to="191" fromLane="0" toLane="0"/>
    <connection from="181" to="195" fromLane="0" toLane="0"/>
    <connection from="181" to="198" fromLane="0" toLane="0"/>
    <connection from="207" to="182" fromLane="0" toLane="0"/>
    <connection from="210" to="183" fromLane="0" toLane="0"/>
    <connection from="219" to="183" fromLane="0" toLane="0"/>
    <connection from="184" to="201" fromLane="0" toLane="0"/>
    <connection from="184" to="204" fromLane="0" toLane="0"/>
    <connection from="182"/>
    <connection from="183"/>
    <connection from="185"/>
    <connection from="188"/>
    <connection from="189"/>
    <connection from="191"/>
</connections>
