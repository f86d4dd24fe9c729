<?xml version="1.0" encoding="UTF-8"?>
<tlLogics>
    <tlLogic id="J0" type="static" programID="womd" offset="0">
        <phase duration="5.9" state="ggGrrrrrggGrrrrr"/>
        <phase duration="3" state="yyyrrrrryyyrrrrr"/>
        <phase duration="0.2" state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <connection from="260" to="268" fromLane="0" toLane="0" tl="J0" linkIndex="2"/>
    <connection from="260" to="270" fromLane="0" toLane="0" tl="J0" linkIndex="1"/>
    <connection from="260" to="275" fromLane="0" toLane="0" tl="J0" linkIndex="0"/>
    <connection from="262" to="261" fromLane="0" toLane="0" tl="J0" linkIndex="3"/>
    <connection from="263" to="275" fromLane="0" toLane="0" tl="J0" linkIndex="4"/>
    <connection from="264" to="276" fromLane="0" toLane="0" tl="J0" linkIndex="5"/>
    <connection from="265" to="270" fromLane="0" toLane="0" tl="J0" linkIndex="7"/>
    <connection from="265" to="277" fromLane="0" toLane="0" tl="J0" linkIndex="6"/>
    <connection from="269" to="261" fromLane="0" toLane="0" tl="J0" linkIndex="9"/>
    <connection from="269" to="266" fromLane="0" toLane="0" tl="J0" linkIndex="8"/>
    <connection from="269" to="277" fromLane="0" toLane="0" tl="J0" linkIndex="10"/>
    <connection from="271" to="270" fromLane="0" toLane="0" tl="J0" linkIndex="11"/>
    <connection from="272" to="266" fromLane="0" toLane="0" tl="J0" linkIndex="12"/>
    <connection from="273" to="267" fromLane="0" toLane="0" tl="J0" linkIndex="13"/>
    <connection from="274" to="261" fromLane="0" toLane="0" tl="J0" linkIndex="15"/>
    <connection from="274" to="268" fromLane="0" toLane="0" tl="J0" linkIndex="14"/>
</tlLogics>
