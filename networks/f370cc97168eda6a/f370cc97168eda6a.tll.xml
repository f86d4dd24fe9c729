<?xml version="1.0" encoding="UTF-8"?>
<tlLogics>
    <tlLogic id="J0" type="static" programID="womd" offset="0">
        <phase duration="0.2" state="rrrgggggrrrggggg"/>
        <phase duration="3" state="rrryyyyyrrryyyyy"/>
        <phase duration="1.5" state="rrrrrrrrrrrrrrrr"/>
        <phase duration="4.4" state="ggGrrrrrggGrrrrr"/>
    </tlLogic>
    <connection from="216" to="223" fromLane="0" toLane="0" tl="J0" linkIndex="2"/>
    <connection from="216" to="225" fromLane="0" toLane="0" tl="J0" linkIndex="1"/>
    <connection from="216" to="229" fromLane="0" toLane="0" tl="J0" linkIndex="0"/>
    <connection from="218" to="217" fromLane="0" toLane="0" tl="J0" linkIndex="3"/>
    <connection from="218" to="229" fromLane="0" toLane="0" tl="J0" linkIndex="4"/>
    <connection from="219" to="230" fromLane="0" toLane="0" tl="J0" linkIndex="5"/>
    <connection from="220" to="225" fromLane="0" toLane="0" tl="J0" linkIndex="7"/>
    <connection from="220" to="231" fromLane="0" toLane="0" tl="J0" linkIndex="6"/>
    <connection from="224" to="217" fromLane="0" toLane="0" tl="J0" linkIndex="9"/>
    <connection from="224" to="221" fromLane="0" toLane="0" tl="J0" linkIndex="8"/>
    <connection from="224" to="231" fromLane="0" toLane="0" tl="J0" linkIndex="10"/>
    <connection from="226" to="221" fromLane="0" toLane="0" tl="J0" linkIndex="12"/>
    <connection from="226" to="225" fromLane="0" toLane="0" tl="J0" linkIndex="11"/>
    <connection from="227" to="222" fromLane="0" toLane="0" tl="J0" linkIndex="13"/>
    <connection from="228" to="217" fromLane="0" toLane="0" tl="J0" linkIndex="15"/>
    <connection from="228" to="223" fromLane="0" toLane="0" tl="J0" linkIndex="14"/>
</tlLogics>
