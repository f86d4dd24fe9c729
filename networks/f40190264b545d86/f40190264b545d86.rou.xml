<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.63x0.77" vClass="bicycle" length="1.63" width="0.77" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.70x0.67" vClass="bicycle" length="1.70" width="0.67" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.90x0.63" vClass="bicycle" length="1.90" width="0.63" minGap="0.5" guiShape="bicycle"/>
    <vType id="ped_ignoring_0.54x0.56" vClass="ignoring" length="0.54" width="0.56" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.73x0.63" vClass="ignoring" length="0.73" width="0.63" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.80x0.70" vClass="ignoring" length="0.80" width="0.70" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="veh_passenger_4.17x2.09" vClass="passenger" length="4.17" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.26x2.05" vClass="passenger" length="4.26" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.31x1.84" vClass="passenger" length="4.31" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.33x2.00" vClass="passenger" length="4.33" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.35x2.15" vClass="passenger" length="4.35" width="2.15" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.46x1.91" vClass="passenger" length="4.46" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.47x1.90" vClass="passenger" length="4.47" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.48x2.11" vClass="passenger" length="4.48" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.49x1.85" vClass="passenger" length="4.49" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.54x1.99" vClass="passenger" length="4.54" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.64x1.88" vClass="passenger" length="4.64" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.67x2.13" vClass="passenger" length="4.67" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.76x2.12" vClass="passenger" length="4.76" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.79x1.92" vClass="passenger" length="4.79" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.82x2.12" vClass="passenger" length="4.82" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.84x2.12" vClass="passenger" length="4.84" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.91x1.91" vClass="passenger" length="4.91" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.96x1.91" vClass="passenger" length="4.96" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.97x2.07" vClass="passenger" length="4.97" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.03x1.95" vClass="passenger" length="5.03" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.11x1.82" vClass="passenger" length="5.11" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.20x1.90" vClass="passenger" length="5.20" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.22x1.88" vClass="passenger" length="5.22" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.27x1.80" vClass="passenger" length="5.27" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.39x1.99" vClass="passenger" length="5.39" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.71x2.39" vClass="passenger" length="7.71" width="2.39" minGap="0.5" guiShape="passenger"/>
    <vehicle id="286" type="veh_passenger_4.67x2.13" depart="0.0" departLane="0" departPos="79.37" departSpeed="7.73">
        <route edges="230 228"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="890" type="ped_ignoring_0.54x0.56" depart="0.0" departLane="0" departPos="0.00" departSpeed="0.00">
        <route edges="229"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="1220" type="veh_passenger_5.39x1.99" depart="0.0" departLane="0" departPos="59.49" departSpeed="13.41">
        <route edges="231"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="1423" type="ped_ignoring_0.80x0.70" depart="0.0" departLane="0" departPos="66.51" departSpeed="0.00">
        <route edges="223"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="1515" type="veh_passenger_5.11x1.82" depart="0.0" departLane="0" departPos="61.17" departSpeed="0.00">
        <route edges="218"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="1763" type="veh_passenger_4.54x1.99" depart="0.0" departLane="0" departPos="75.31" departSpeed="0.00">
        <route edges="218"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="1819" type="veh_passenger_5.03x1.95" depart="0.0" departLane="0" departPos="75.06" departSpeed="0.00">
        <route edges="219"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="2011" type="cyc_bicycle_1.70x0.67" depart="0.0" departLane="0" departPos="66.51" departSpeed="5.32">
        <route edges="223 229"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="2113" type="veh_passenger_5.22x1.88" depart="0.0" departLane="0" departPos="79.37" departSpeed="10.95">
        <route edges="230 224"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="2241" type="veh_passenger_4.82x2.12" depart="0.0" departLane="0" departPos="71.59" departSpeed="7.46">
        <route edges="230 228"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="2339" type="veh_passenger_4.91x1.91" depart="0.0" departLane="0" departPos="52.31" departSpeed="9.21">
        <route edges="230"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="2879" type="ped_ignoring_0.73x0.63" depart="0.0" departLane="0" departPos="0.00" departSpeed="0.00">
        <route edges="231"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="2906" type="veh_passenger_4.26x2.05" depart="0.0" departLane="0" departPos="79.37" departSpeed="12.10">
        <route edges="230 224"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="2942" type="veh_passenger_4.33x2.00" depart="0.0" departLane="0" departPos="54.52" departSpeed="0.00">
        <route edges="226"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="2955" type="veh_passenger_4.35x2.15" depart="0.0" departLane="0" departPos="54.51" departSpeed="0.00">
        <route edges="227"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="3115" type="veh_passenger_4.84x2.12" depart="0.0" departLane="0" departPos="54.26" departSpeed="0.00">
        <route edges="225"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="3372" type="veh_passenger_4.31x1.84" depart="0.0" departLane="0" departPos="68.38" departSpeed="0.00">
        <route edges="218"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="3398" type="veh_passenger_5.20x1.90" depart="0.0" departLane="0" departPos="66.51" departSpeed="6.43">
        <route edges="223 231"/>
        <param key="womd_track_index" value="20"/>
    </vehicle>
    <vehicle id="3419" type="veh_passenger_4.46x1.91" depart="0.0" departLane="0" departPos="53.84" departSpeed="0.05">
        <route edges="218"/>
        <param key="womd_track_index" value="21"/>
    </vehicle>
    <vehicle id="3424" type="cyc_bicycle_1.90x0.63" depart="0.0" departLane="0" departPos="18.38" departSpeed="5.73">
        <route edges="222"/>
        <param key="womd_track_index" value="22"/>
    </vehicle>
    <vehicle id="3704" type="veh_passenger_7.71x2.39" depart="0.0" departLane="0" departPos="59.12" departSpeed="6.99">
        <route edges="223 231"/>
        <param key="womd_track_index" value="23"/>
    </vehicle>
    <vehicle id="3837" type="cyc_bicycle_1.63x0.77" depart="0.0" departLane="0" departPos="10.36" departSpeed="5.64">
        <route edges="222"/>
        <param key="womd_track_index" value="24"/>
    </vehicle>
    <vehicle id="3904" type="veh_passenger_4.79x1.92" depart="0.0" departLane="0" departPos="62.69" departSpeed="5.10">
        <route edges="219"/>
        <param key="womd_track_index" value="25"/>
    </vehicle>
    <vehicle id="4513" type="veh_passenger_4.97x2.07" depart="0.0" departLane="0" departPos="38.76" departSpeed="13.22">
        <route edges="231"/>
        <param key="womd_track_index" value="28"/>
    </vehicle>
    <vehicle id="4919" type="veh_passenger_4.76x2.12" depart="0.0" departLane="0" departPos="75.20" departSpeed="0.00">
        <route edges="220"/>
        <param key="womd_track_index" value="31"/>
    </vehicle>
    <vehicle id="3932" type="veh_passenger_4.49x1.85" depart="0.1" departLane="0" departPos="4.59" departSpeed="13.41">
        <route edges="223 231"/>
        <param key="womd_track_index" value="26"/>
    </vehicle>
    <vehicle id="4094" type="veh_passenger_4.96x1.91" depart="0.6" departLane="0" departPos="5.06" departSpeed="13.41">
        <route edges="230"/>
        <param key="womd_track_index" value="27"/>
    </vehicle>
    <vehicle id="4556" type="veh_passenger_5.27x1.80" depart="2.2" departLane="0" departPos="5.37" departSpeed="13.41">
        <route edges="230"/>
        <param key="womd_track_index" value="29"/>
    </vehicle>
    <vehicle id="2807" type="veh_passenger_4.64x1.88" depart="2.3" departLane="0" departPos="4.73" departSpeed="14.55">
        <route edges="219"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="3003" type="veh_passenger_4.17x2.09" depart="2.3" departLane="0" departPos="4.27" departSpeed="12.63">
        <route edges="223"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="4704" type="veh_passenger_4.48x2.11" depart="3.9" departLane="0" departPos="4.58" departSpeed="12.00">
        <route edges="230"/>
        <param key="womd_track_index" value="30"/>
    </vehicle>
    <vehicle id="454" type="veh_passenger_4.47x1.90" depart="7.3" departLane="0" departPos="4.57" departSpeed="12.58">
        <route edges="230"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
</routes>
