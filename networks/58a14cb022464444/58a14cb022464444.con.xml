<?xml version="1.0" encoding="UTF-8"?>
<connections>
    <connection from="180" to="200" fromLane="0" toLane="0"/>
    <connection from="227" to="185" fromLane="0" toLane="0"/>
    <connection from="186" to="209" fromLane="0" toLane="0"/>
    <connection from="187" to="212" fromLane="0" toLane="0"/>
    <connection from="224" to="188" fromLane="0" toLane="0"/>
    <connection from="206" to="189" fromLane="0" toLane="0"/>
    <connection from="190" to="215" fromLane="0" toLane="0"/>
    <connection from="191" to="218" fromLane="0" toLane="0"/>
    <connection from="192" to="221" fromLane="0" toLane="0"/>
    <connection from="200" to="193" fromLane="0" toLane="0"/>
    <connection from="203" to="194" fromLane="0" toLane="0"/>
    <connection from="181" to="203" fromLane="0" toLane="0"/>
    <connection from="212" to="195" fromLane="0" toLane="0"/>
    <connection from="196" to="224" fromLane="0" toLane="0"/>
    <connection from="197" to="227" fromLane="0" toLane="0"/>
    <connection from="209" to="198" fromLane="0" toLane="0"/>
    <connection from="221" to="199" fromLane="0" toLane="0"/>
    <connection from="182" to="206" fromLane="0" toLane="0"/>
    <connection from="215" to="183" fromLane="0" toLane="0"/>
    <connection from="218" to="184" fromLane="0" toLane="0"/>
    <connection from="183"/>
    <connection from="184"/>
    <connection from="185"/>
    <connection from="188"/>
    <connection from="189"/>
    <connection from="193"/>
    <connection from="194"/>
    <connection from="195"/>
    <connection from="198"/>
    <connection from="199"/>
</connections>
