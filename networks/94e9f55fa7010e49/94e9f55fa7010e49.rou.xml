<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.85x0.64" vClass="bicycle" length="1.85" width="0.64" minGap="0.5" guiShape="bicycle"/>
    <vType id="ped_ignoring_0.57x0.52" vClass="ignoring" length="0.57" width="0.52" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="veh_passenger_4.12x2.13" vClass="passenger" length="4.12" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.14x1.88" vClass="passenger" length="4.14" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.20x1.83" vClass="passenger" length="4.20" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.22x1.83" vClass="passenger" length="4.22" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.23x1.87" vClass="passenger" length="4.23" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.32x1.89" vClass="passenger" length="4.32" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.34x2.09" vClass="passenger" length="4.34" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.38x1.80" vClass="passenger" length="4.38" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.40x2.06" vClass="passenger" length="4.40" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.43x1.97" vClass="passenger" length="4.43" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.43x2.09" vClass="passenger" length="4.43" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.49x1.85" vClass="passenger" length="4.49" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.49x1.95" vClass="passenger" length="4.49" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.50x1.99" vClass="passenger" length="4.50" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.52x1.90" vClass="passenger" length="4.52" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.58x1.90" vClass="passenger" length="4.58" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.58x1.94" vClass="passenger" length="4.58" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.61x1.96" vClass="passenger" length="4.61" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.62x1.88" vClass="passenger" length="4.62" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.67x2.13" vClass="passenger" length="4.67" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.83x1.91" vClass="passenger" length="4.83" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.04x1.97" vClass="passenger" length="5.04" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.08x1.82" vClass="passenger" length="5.08" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.08x1.96" vClass="passenger" length="5.08" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.09x1.86" vClass="passenger" length="5.09" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.09x2.11" vClass="passenger" length="5.09" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.11x2.02" vClass="passenger" length="5.11" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.17x1.91" vClass="passenger" length="5.17" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.22x1.91" vClass="passenger" length="5.22" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.36x1.81" vClass="passenger" length="5.36" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.36x1.89" vClass="passenger" length="5.36" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.77x2.45" vClass="passenger" length="6.77" width="2.45" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.42x2.28" vClass="passenger" length="7.42" width="2.28" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.76x2.34" vClass="passenger" length="7.76" width="2.34" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.88x2.29" vClass="passenger" length="7.88" width="2.29" minGap="0.5" guiShape="passenger"/>
    <vehicle id="24" type="veh_passenger_4.40x2.06" depart="0.0" departLane="0" departPos="46.75" departSpeed="0.00">
        <route edges="64"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="65" type="veh_passenger_5.09x2.11" depart="0.0" departLane="0" departPos="58.51" departSpeed="14.61">
        <route edges="67 61"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="70" type="veh_passenger_4.12x2.13" depart="0.0" departLane="0" departPos="52.48" departSpeed="14.97">
        <route edges="62"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="540" type="veh_passenger_4.83x1.91" depart="0.0" departLane="0" departPos="53.95" departSpeed="12.30">
        <route edges="61"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="809" type="veh_passenger_4.52x1.90" depart="0.0" departLane="0" departPos="53.99" departSpeed="0.11">
        <route edges="71"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="1067" type="veh_passenger_4.49x1.85" depart="0.0" departLane="0" departPos="43.68" departSpeed="0.00">
        <route edges="72"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="1548" type="veh_passenger_6.77x2.45" depart="0.0" departLane="0" departPos="35.57" departSpeed="11.85">
        <route edges="61"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="1607" type="veh_passenger_4.38x1.80" depart="0.0" departLane="0" departPos="37.91" departSpeed="11.03">
        <route edges="63"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="1686" type="veh_passenger_5.36x1.81" depart="0.0" departLane="0" departPos="69.04" departSpeed="0.00">
        <route edges="72 62"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="2274" type="veh_passenger_5.36x1.89" depart="0.0" departLane="0" departPos="69.04" departSpeed="0.00">
        <route edges="71 65"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="2285" type="veh_passenger_4.43x1.97" depart="0.0" departLane="0" departPos="43.49" departSpeed="11.55">
        <route edges="68 62"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="2345" type="ped_ignoring_0.57x0.52" depart="0.0" departLane="0" departPos="68.54" departSpeed="0.00">
        <route edges="64"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="2576" type="veh_passenger_4.67x2.13" depart="0.0" departLane="0" departPos="39.84" departSpeed="0.00">
        <route edges="64"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="2591" type="veh_passenger_5.09x1.86" depart="0.0" departLane="0" departPos="59.47" departSpeed="0.00">
        <route edges="59 73"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="2763" type="cyc_bicycle_1.85x0.64" depart="0.0" departLane="0" departPos="50.43" departSpeed="5.02">
        <route edges="60"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="2874" type="veh_passenger_5.17x1.91" depart="0.0" departLane="0" departPos="59.47" departSpeed="0.00">
        <route edges="59 73"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="3060" type="veh_passenger_4.62x1.88" depart="0.0" departLane="0" departPos="67.65" departSpeed="0.00">
        <route edges="64 74"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="3091" type="veh_passenger_4.34x2.09" depart="0.0" departLane="0" departPos="2.20" departSpeed="15.65">
        <route edges="62"/>
        <param key="womd_track_index" value="20"/>
    </vehicle>
    <vehicle id="3234" type="veh_passenger_4.58x1.94" depart="0.0" departLane="0" departPos="53.83" departSpeed="0.00">
        <route edges="64"/>
        <param key="womd_track_index" value="21"/>
    </vehicle>
    <vehicle id="3319" type="veh_passenger_4.20x1.83" depart="0.0" departLane="0" departPos="60.53" departSpeed="0.00">
        <route edges="64 74"/>
        <param key="womd_track_index" value="22"/>
    </vehicle>
    <vehicle id="3387" type="veh_passenger_4.50x1.99" depart="0.0" departLane="0" departPos="58.67" departSpeed="13.81">
        <route edges="67 61"/>
        <param key="womd_track_index" value="24"/>
    </vehicle>
    <vehicle id="3473" type="veh_passenger_5.22x1.91" depart="0.0" departLane="0" departPos="58.67" departSpeed="9.06">
        <route edges="68 74"/>
        <param key="womd_track_index" value="25"/>
    </vehicle>
    <vehicle id="3542" type="veh_passenger_7.76x2.34" depart="0.0" departLane="0" departPos="43.18" departSpeed="3.13">
        <route edges="71"/>
        <param key="womd_track_index" value="26"/>
    </vehicle>
    <vehicle id="3645" type="veh_passenger_5.08x1.96" depart="0.0" departLane="0" departPos="15.89" departSpeed="11.44">
        <route edges="61"/>
        <param key="womd_track_index" value="27"/>
    </vehicle>
    <vehicle id="3681" type="veh_passenger_4.58x1.90" depart="0.0" departLane="0" departPos="61.17" departSpeed="0.00">
        <route edges="71"/>
        <param key="womd_track_index" value="28"/>
    </vehicle>
    <vehicle id="3762" type="veh_passenger_4.49x1.95" depart="0.0" departLane="0" departPos="7.77" departSpeed="15.65">
        <route edges="67"/>
        <param key="womd_track_index" value="29"/>
    </vehicle>
    <vehicle id="3929" type="veh_passenger_4.32x1.89" depart="0.0" departLane="0" departPos="31.93" departSpeed="15.65">
        <route edges="67 61"/>
        <param key="womd_track_index" value="30"/>
    </vehicle>
    <vehicle id="4066" type="veh_passenger_5.08x1.82" depart="0.0" departLane="0" departPos="51.26" departSpeed="0.00">
        <route edges="72"/>
        <param key="womd_track_index" value="31"/>
    </vehicle>
    <vehicle id="4406" type="veh_passenger_4.22x1.83" depart="0.0" departLane="0" departPos="67.64" departSpeed="0.00">
        <route edges="63 73"/>
        <param key="womd_track_index" value="32"/>
    </vehicle>
    <vehicle id="4930" type="veh_passenger_4.43x2.09" depart="0.0" departLane="0" departPos="26.61" departSpeed="15.36">
        <route edges="62"/>
        <param key="womd_track_index" value="35"/>
    </vehicle>
    <vehicle id="4958" type="veh_passenger_7.42x2.28" depart="0.0" departLane="0" departPos="61.18" departSpeed="0.00">
        <route edges="72"/>
        <param key="womd_track_index" value="36"/>
    </vehicle>
    <vehicle id="1830" type="veh_passenger_5.11x2.02" depart="1.6" departLane="0" departPos="5.21" departSpeed="15.65">
        <route edges="67"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="4864" type="veh_passenger_5.04x1.97" depart="3.2" departLane="0" departPos="5.14" departSpeed="12.93">
        <route edges="68"/>
        <param key="womd_track_index" value="34"/>
    </vehicle>
    <vehicle id="3345" type="veh_passenger_4.14x1.88" depart="6.0" departLane="0" departPos="4.24" departSpeed="15.65">
        <route edges="59"/>
        <param key="womd_track_index" value="23"/>
    </vehicle>
    <vehicle id="3056" type="veh_passenger_7.88x2.29" depart="6.2" departLane="0" departPos="7.98" departSpeed="13.13">
        <route edges="63"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="3059" type="veh_passenger_4.23x1.87" depart="7.1" departLane="0" departPos="4.33" departSpeed="15.65">
        <route edges="59"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="4752" type="veh_passenger_4.61x1.96" depart="8.4" departLane="0" departPos="4.71" departSpeed="12.47">
        <route edges="64"/>
        <param key="womd_track_index" value="33"/>
    </vehicle>
</routes>
