<?xml version="1.0" encoding="UTF-8"?>
<tlLogics>
    <tlLogic id="J0" type="static" programID="womd" offset="0">
        <phase duration="9.1" state="rGGGrrrrrGGGrrrr"/>
    </tlLogic>
    <connection from="276" to="292" fromLane="0" toLane="0" tl="J0" linkIndex="0"/>
    <connection from="277" to="288" fromLane="0" toLane="0" tl="J0" linkIndex="1"/>
    <connection from="278" to="284" fromLane="0" toLane="0" tl="J0" linkIndex="3"/>
    <connection from="278" to="289" fromLane="0" toLane="0" tl="J0" linkIndex="2"/>
    <connection from="281" to="279" fromLane="0" toLane="0" tl="J0" linkIndex="4"/>
    <connection from="281" to="292" fromLane="0" toLane="0" tl="J0" linkIndex="5"/>
    <connection from="282" to="289" fromLane="0" toLane="0" tl="J0" linkIndex="7"/>
    <connection from="282" to="293" fromLane="0" toLane="0" tl="J0" linkIndex="6"/>
    <connection from="285" to="283" fromLane="0" toLane="0" tl="J0" linkIndex="8"/>
    <connection from="286" to="279" fromLane="0" toLane="0" tl="J0" linkIndex="9"/>
    <connection from="287" to="280" fromLane="0" toLane="0" tl="J0" linkIndex="10"/>
    <connection from="287" to="293" fromLane="0" toLane="0" tl="J0" linkIndex="11"/>
    <connection from="290" to="283" fromLane="0" toLane="0" tl="J0" linkIndex="13"/>
    <connection from="290" to="288" fromLane="0" toLane="0" tl="J0" linkIndex="12"/>
    <connection from="291" to="280" fromLane="0" toLane="0" tl="J0" linkIndex="15"/>
    <connection from="291" to="284" fromLane="0" toLane="0" tl="J0" linkIndex="14"/>
</tlLogics>
