<?xml version="1.0" encoding="UTF-8"?>
<connections>
    <connection from="185" to="209" fromLane="0" toLane="0"/>
    <connection from="242" to="190" fromLane="0" toLane="0"/>
    <connection from="191" to="218" fromLane="0" toLane="0"/>
    <connection from="192" to="221" fromLane="0" toLane="0"/>
    <connection from="193" to="224" fromLane="0" toLane="0"/>
    <connection from="236" to="194" fromLane="0" toLane="0"/>
    <connection from="239" to="195" fromLane="0" toLane="0"/>
    <connection from="215" to="196" fromLane="0" toLane="0"/>
    <connection from="197" to="227" fromLane="0" toLane="0"/>
    <connection from="198" to="230" fromLane="0" toLane="0"/>
    <connection from="199" to="233" fromLane="0" toLane="0"/>
    <connection from="186" to="212" fromLane="0" toLane="0"/>
    <connection from="209" to="200" fromLane="0" toLane="0"/>
    <connection from="212" to="201" fromLane="0" toLane="0"/>
    <connection from="224" to="202" fromLane="0" toLane="0"/>
    <connection from="203" to="236" fromLane="0" toLane="0"/>
    <connection from="204" to="239" fromLane="0" toLane="0"/>
    <connection from="205" to="242" fromLane="0" toLane="0"/>
    <connection from="218" to="206" fromLane="0" toLane="0"/>
    <connection from="221" to="207" fromLane="0" toLane="0"/>
    <connection from="233" to="208" fromLane="0" toLane="0"/>
    <connection from="187" to="215" fromLane="0" toLane="0"/>
    <connection from="227" to="188" fromLane="0" toLane="0"/>
    <connection from="230" to="189" fromLane="0" toLane="0"/>
    <connection from="188"/>
    <connection from="189"/>
    <connection from="190"/>
    <connection from="194"/>
    <connection from="195"/>
    <connection from="196"/>
    <connection from="200"/>
    <connection from="201"/>
    <connection from="202"/>
    <connection from="206"/>
    <connection from="207"/>
    <connection from="208"/>
</connections>
