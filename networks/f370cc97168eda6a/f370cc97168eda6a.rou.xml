<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.68x0.84" vClass="bicycle" length="1.68" width="0.84" minGap="0.5" guiShape="bicycle"/>
    <vType id="veh_passenger_4.14x1.94" vClass="passenger" length="4.14" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.19x2.07" vClass="passenger" length="4.19" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.29x2.15" vClass="passenger" length="4.29" width="2.15" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.33x1.99" vClass="passenger" length="4.33" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.36x1.89" vClass="passenger" length="4.36" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.39x1.80" vClass="passenger" length="4.39" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.40x1.83" vClass="passenger" length="4.40" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.47x2.14" vClass="passenger" length="4.47" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.53x2.01" vClass="passenger" length="4.53" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.53x2.14" vClass="passenger" length="4.53" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.54x2.07" vClass="passenger" length="4.54" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.60x1.85" vClass="passenger" length="4.60" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.66x1.81" vClass="passenger" length="4.66" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.67x2.10" vClass="passenger" length="4.67" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.68x2.10" vClass="passenger" length="4.68" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.68x2.14" vClass="passenger" length="4.68" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.71x2.02" vClass="passenger" length="4.71" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.76x1.91" vClass="passenger" length="4.76" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.77x1.83" vClass="passenger" length="4.77" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.77x1.84" vClass="passenger" length="4.77" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.86x1.94" vClass="passenger" length="4.86" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.90x2.12" vClass="passenger" length="4.90" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.96x1.91" vClass="passenger" length="4.96" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.04x2.09" vClass="passenger" length="5.04" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.07x1.83" vClass="passenger" length="5.07" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.07x1.89" vClass="passenger" length="5.07" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.15x1.82" vClass="passenger" length="5.15" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.15x2.06" vClass="passenger" length="5.15" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.25x1.92" vClass="passenger" length="5.25" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.39x2.12" vClass="passenger" length="5.39" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.01x2.39" vClass="passenger" length="6.01" width="2.39" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.58x2.58" vClass="passenger" length="7.58" width="2.58" minGap="0.5" guiShape="passenger"/>
    <vehicle id="81" type="veh_passenger_4.77x1.84" depart="0.0" departLane="0" departPos="37.44" departSpeed="8.12">
        <route edges="226"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="84" type="veh_passenger_4.68x2.10" depart="0.0" departLane="0" departPos="30.34" departSpeed="0.42">
        <route edges="224"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="196" type="veh_passenger_5.39x2.12" depart="0.0" departLane="0" departPos="26.05" departSpeed="9.11">
        <route edges="216"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="352" type="veh_passenger_4.68x2.14" depart="0.0" departLane="0" departPos="45.18" departSpeed="0.00">
        <route edges="224"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="735" type="veh_passenger_4.53x2.14" depart="0.0" departLane="0" departPos="41.11" departSpeed="11.18">
        <route edges="229"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="1531" type="veh_passenger_4.29x2.15" depart="0.0" departLane="0" departPos="57.67" departSpeed="0.00">
        <route edges="226 225"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="1556" type="veh_passenger_4.53x2.01" depart="0.0" departLane="0" departPos="75.69" departSpeed="0.00">
        <route edges="216 225"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="1697" type="veh_passenger_4.33x1.99" depart="0.0" departLane="0" departPos="46.84" departSpeed="10.59">
        <route edges="223"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="1781" type="veh_passenger_5.07x1.89" depart="0.0" departLane="0" departPos="61.28" departSpeed="0.02">
        <route edges="216"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="2032" type="veh_passenger_4.14x1.94" depart="0.0" departLane="0" departPos="57.67" departSpeed="0.00">
        <route edges="226 221"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="2264" type="veh_passenger_4.76x1.91" depart="0.0" departLane="0" departPos="37.99" departSpeed="0.01">
        <route edges="224"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="2464" type="cyc_bicycle_1.68x0.84" depart="0.0" departLane="0" departPos="66.24" departSpeed="6.51">
        <route edges="220 231"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="2801" type="veh_passenger_4.86x1.94" depart="0.0" departLane="0" departPos="68.66" departSpeed="0.00">
        <route edges="216 225"/>
        <param key="womd_track_index" value="20"/>
    </vehicle>
    <vehicle id="2933" type="veh_passenger_5.25x1.92" depart="0.0" departLane="0" departPos="10.37" departSpeed="10.07">
        <route edges="219"/>
        <param key="womd_track_index" value="21"/>
    </vehicle>
    <vehicle id="3062" type="veh_passenger_4.19x2.07" depart="0.0" departLane="0" departPos="48.36" departSpeed="4.04">
        <route edges="216"/>
        <param key="womd_track_index" value="22"/>
    </vehicle>
    <vehicle id="3675" type="veh_passenger_7.58x2.58" depart="0.0" departLane="0" departPos="66.24" departSpeed="10.48">
        <route edges="219 230"/>
        <param key="womd_track_index" value="23"/>
    </vehicle>
    <vehicle id="3983" type="veh_passenger_5.04x2.09" depart="0.0" departLane="0" departPos="51.17" departSpeed="11.18">
        <route edges="218 217"/>
        <param key="womd_track_index" value="24"/>
    </vehicle>
    <vehicle id="4057" type="veh_passenger_4.60x1.85" depart="0.0" departLane="0" departPos="59.25" departSpeed="0.00">
        <route edges="224 217"/>
        <param key="womd_track_index" value="25"/>
    </vehicle>
    <vehicle id="4397" type="veh_passenger_4.54x2.07" depart="0.0" departLane="0" departPos="7.75" departSpeed="10.37">
        <route edges="220"/>
        <param key="womd_track_index" value="28"/>
    </vehicle>
    <vehicle id="4408" type="veh_passenger_5.15x1.82" depart="0.0" departLane="0" departPos="13.59" departSpeed="10.42">
        <route edges="227"/>
        <param key="womd_track_index" value="29"/>
    </vehicle>
    <vehicle id="4414" type="veh_passenger_4.47x2.14" depart="0.0" departLane="0" departPos="52.15" departSpeed="0.00">
        <route edges="224 221"/>
        <param key="womd_track_index" value="30"/>
    </vehicle>
    <vehicle id="4504" type="veh_passenger_4.90x2.12" depart="0.0" departLane="0" departPos="12.87" departSpeed="11.18">
        <route edges="229"/>
        <param key="womd_track_index" value="31"/>
    </vehicle>
    <vehicle id="4790" type="veh_passenger_6.01x2.39" depart="0.0" departLane="0" departPos="22.39" departSpeed="10.85">
        <route edges="218"/>
        <param key="womd_track_index" value="32"/>
    </vehicle>
    <vehicle id="4073" type="veh_passenger_4.77x1.83" depart="0.9" departLane="0" departPos="4.87" departSpeed="11.18">
        <route edges="216"/>
        <param key="womd_track_index" value="26"/>
    </vehicle>
    <vehicle id="338" type="veh_passenger_4.40x1.83" depart="4.0" departLane="0" departPos="4.50" departSpeed="9.91">
        <route edges="226"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="2449" type="veh_passenger_4.67x2.10" depart="4.7" departLane="0" departPos="4.77" departSpeed="10.23">
        <route edges="216"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="4078" type="veh_passenger_4.39x1.80" depart="5.0" departLane="0" departPos="4.48" departSpeed="11.18">
        <route edges="220"/>
        <param key="womd_track_index" value="27"/>
    </vehicle>
    <vehicle id="2272" type="veh_passenger_4.36x1.89" depart="5.6" departLane="0" departPos="4.46" departSpeed="9.62">
        <route edges="218"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="1835" type="veh_passenger_4.66x1.81" depart="7.3" departLane="0" departPos="4.76" departSpeed="11.18">
        <route edges="219"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="243" type="veh_passenger_5.15x2.06" depart="7.9" departLane="0" departPos="5.24" departSpeed="11.18">
        <route edges="227"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="1139" type="veh_passenger_5.07x1.83" depart="8.1" departLane="0" departPos="5.17" departSpeed="11.18">
        <route edges="218"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="2353" type="veh_passenger_4.71x2.02" depart="8.3" departLane="0" departPos="4.81" departSpeed="10.20">
        <route edges="224"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="50" type="veh_passenger_4.96x1.91" depart="9.0" departLane="0" departPos="2.58" departSpeed="10.69">
        <route edges="219"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
</routes>
