<?xml version="1.0" encoding="UTF-8"?>
<tlLogics>
    <tlLogic id="J0" type="static" programID="womd" offset="0">
        <phase duration="3.5" state="gggrrrgggrrr"/>
        <phase duration="3" state="yyyrrryyyrrr"/>
        <phase duration="1.5" state="rrrrrrrrrrrr"/>
        <phase duration="1.1" state="rrrgggrrrggg"/>
    </tlLogic>
    <connection from="267" to="270" fromLane="0" toLane="0" tl="J0" linkIndex="2"/>
    <connection from="267" to="272" fromLane="0" toLane="0" tl="J0" linkIndex="1"/>
    <connection from="267" to="274" fromLane="0" toLane="0" tl="J0" linkIndex="0"/>
    <connection from="269" to="268" fromLane="0" toLane="0" tl="J0" linkIndex="3"/>
    <connection from="269" to="272" fromLane="0" toLane="0" tl="J0" linkIndex="5"/>
    <connection from="269" to="274" fromLane="0" toLane="0" tl="J0" linkIndex="4"/>
    <connection from="271" to="268" fromLane="0" toLane="0" tl="J0" linkIndex="7"/>
    <connection from="271" to="270" fromLane="0" toLane="0" tl="J0" linkIndex="6"/>
    <connection from="271" to="274" fromLane="0" toLane="0" tl="J0" linkIndex="8"/>
    <connection from="273" to="268" fromLane="0" toLane="0" tl="J0" linkIndex="11"/>
    <connection from="273" to="270" fromLane="0" toLane="0" tl="J0" linkIndex="10"/>
    <connection from="273" to="272" fromLane="0" toLane="0" tl="J0" linkIndex="9"/>
</tlLogics>
