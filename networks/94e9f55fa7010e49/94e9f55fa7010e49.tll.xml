<?xml version="1.0" encoding="UTF-8"?>
<tlLogics>
    <tlLogic id="J0" type="static" programID="womd" offset="0">
        <phase duration="0.9" state="gggGrrrrgggGrrrr"/>
        <phase duration="3" state="yyyyrrrryyyyrrrr"/>
        <phase duration="1.5" state="rrrrrrrrrrrrrrrr"/>
        <phase duration="3.7" state="rrrrgggGrrrrgggG"/>
    </tlLogic>
    <connection from="59" to="69" fromLane="0" toLane="0" tl="J0" linkIndex="1"/>
    <connection from="59" to="73" fromLane="0" toLane="0" tl="J0" linkIndex="0"/>
    <connection from="60" to="66" fromLane="0" toLane="0" tl="J0" linkIndex="3"/>
    <connection from="60" to="70" fromLane="0" toLane="0" tl="J0" linkIndex="2"/>
    <connection from="63" to="61" fromLane="0" toLane="0" tl="J0" linkIndex="4"/>
    <connection from="63" to="73" fromLane="0" toLane="0" tl="J0" linkIndex="5"/>
    <connection from="64" to="70" fromLane="0" toLane="0" tl="J0" linkIndex="7"/>
    <connection from="64" to="74" fromLane="0" toLane="0" tl="J0" linkIndex="6"/>
    <connection from="67" to="61" fromLane="0" toLane="0" tl="J0" linkIndex="9"/>
    <connection from="67" to="65" fromLane="0" toLane="0" tl="J0" linkIndex="8"/>
    <connection from="68" to="62" fromLane="0" toLane="0" tl="J0" linkIndex="10"/>
    <connection from="68" to="74" fromLane="0" toLane="0" tl="J0" linkIndex="11"/>
    <connection from="71" to="65" fromLane="0" toLane="0" tl="J0" linkIndex="13"/>
    <connection from="71" to="69" fromLane="0" toLane="0" tl="J0" linkIndex="12"/>
    <connection from="72" to="62" fromLane="0" toLane="0" tl="J0" linkIndex="15"/>
    <connection from="72" to="66" fromLane="0" toLane="0" tl="J0" linkIndex="14"/>
</tlLogics>
