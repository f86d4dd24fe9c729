<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.66x0.75" vClass="bicycle" length="1.66" width="0.75" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.84x0.74" vClass="bicycle" length="1.84" width="0.74" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.84x0.80" vClass="bicycle" length="1.84" width="0.80" minGap="0.5" guiShape="bicycle"/>
    <vType id="ped_ignoring_0.54x0.58" vClass="ignoring" length="0.54" width="0.58" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.56x0.56" vClass="ignoring" length="0.56" width="0.56" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.59x0.50" vClass="ignoring" length="0.59" width="0.50" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.61x0.77" vClass="ignoring" length="0.61" width="0.77" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.62x0.78" vClass="ignoring" length="0.62" width="0.78" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.62x0.82" vClass="ignoring" length="0.62" width="0.82" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.63x0.60" vClass="ignoring" length="0.63" width="0.60" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.63x0.80" vClass="ignoring" length="0.63" width="0.80" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.64x0.61" vClass="ignoring" length="0.64" width="0.61" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.65x0.74" vClass="ignoring" length="0.65" width="0.74" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.71x0.73" vClass="ignoring" length="0.71" width="0.73" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.75x0.73" vClass="ignoring" length="0.75" width="0.73" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.76x0.55" vClass="ignoring" length="0.76" width="0.55" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.76x0.72" vClass="ignoring" length="0.76" width="0.72" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.81x0.56" vClass="ignoring" length="0.81" width="0.56" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.84x0.53" vClass="ignoring" length="0.84" width="0.53" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.85x0.67" vClass="ignoring" length="0.85" width="0.67" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.87x0.75" vClass="ignoring" length="0.87" width="0.75" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.87x0.76" vClass="ignoring" length="0.87" width="0.76" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.88x0.88" vClass="ignoring" length="0.88" width="0.88" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.89x0.88" vClass="ignoring" length="0.89" width="0.88" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.90x0.71" vClass="ignoring" length="0.90" width="0.71" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="veh_passenger_4.14x1.81" vClass="passenger" length="4.14" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.15x1.97" vClass="passenger" length="4.15" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.15x2.12" vClass="passenger" length="4.15" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.18x1.91" vClass="passenger" length="4.18" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.18x1.95" vClass="passenger" length="4.18" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.19x2.04" vClass="passenger" length="4.19" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.20x1.91" vClass="passenger" length="4.20" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.20x1.93" vClass="passenger" length="4.20" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.21x2.09" vClass="passenger" length="4.21" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.21x2.10" vClass="passenger" length="4.21" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.30x2.03" vClass="passenger" length="4.30" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.33x1.84" vClass="passenger" length="4.33" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.36x1.96" vClass="passenger" length="4.36" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.39x2.01" vClass="passenger" length="4.39" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.42x1.93" vClass="passenger" length="4.42" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.42x1.95" vClass="passenger" length="4.42" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.43x2.08" vClass="passenger" length="4.43" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.44x2.09" vClass="passenger" length="4.44" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.46x2.08" vClass="passenger" length="4.46" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.46x2.12" vClass="passenger" length="4.46" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.47x1.85" vClass="passenger" length="4.47" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.49x1.90" vClass="passenger" length="4.49" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.50x2.05" vClass="passenger" length="4.50" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.51x2.04" vClass="passenger" length="4.51" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.52x2.03" vClass="passenger" length="4.52" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.53x1.91" vClass="passenger" length="4.53" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.55x1.99" vClass="passenger" length="4.55" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.56x2.03" vClass="passenger" length="4.56" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.56x2.13" vClass="passenger" length="4.56" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.57x1.88" vClass="passenger" length="4.57" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.58x1.85" vClass="passenger" length="4.58" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.61x1.80" vClass="passenger" length="4.61" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.64x1.93" vClass="passenger" length="4.64" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.69x1.89" vClass="passenger" length="4.69" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.70x1.99" vClass="passenger" length="4.70" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.71x1.87" vClass="passenger" length="4.71" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.74x1.89" vClass="passenger" length="4.74" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.74x2.04" vClass="passenger" length="4.74" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.77x1.95" vClass="passenger" length="4.77" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.80x1.82" vClass="passenger" length="4.80" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.90x1.87" vClass="passenger" length="4.90" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.90x2.05" vClass="passenger" length="4.90" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.90x2.08" vClass="passenger" length="4.90" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.93x1.94" vClass="passenger" length="4.93" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.93x2.00" vClass="passenger" length="4.93" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.94x1.91" vClass="passenger" length="4.94" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.95x2.07" vClass="passenger" length="4.95" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.96x1.96" vClass="passenger" length="4.96" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.97x1.98" vClass="passenger" length="4.97" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.00x1.94" vClass="passenger" length="5.00" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.01x1.81" vClass="passenger" length="5.01" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.04x2.04" vClass="passenger" length="5.04" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.05x2.01" vClass="passenger" length="5.05" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.09x2.10" vClass="passenger" length="5.09" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.10x1.80" vClass="passenger" length="5.10" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.10x1.94" vClass="passenger" length="5.10" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.11x1.96" vClass="passenger" length="5.11" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.12x2.07" vClass="passenger" length="5.12" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.13x2.11" vClass="passenger" length="5.13" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.15x1.93" vClass="passenger" length="5.15" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.15x1.95" vClass="passenger" length="5.15" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.15x2.11" vClass="passenger" length="5.15" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.16x2.02" vClass="passenger" length="5.16" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.18x2.02" vClass="passenger" length="5.18" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.20x1.93" vClass="passenger" length="5.20" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.21x1.92" vClass="passenger" length="5.21" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.21x1.96" vClass="passenger" length="5.21" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.25x2.14" vClass="passenger" length="5.25" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.26x1.84" vClass="passenger" length="5.26" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.27x1.82" vClass="passenger" length="5.27" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.27x1.96" vClass="passenger" length="5.27" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.28x1.97" vClass="passenger" length="5.28" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.32x1.96" vClass="passenger" length="5.32" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.32x2.06" vClass="passenger" length="5.32" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.33x1.82" vClass="passenger" length="5.33" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.33x2.01" vClass="passenger" length="5.33" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.35x2.09" vClass="passenger" length="5.35" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.36x2.10" vClass="passenger" length="5.36" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.38x1.93" vClass="passenger" length="5.38" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.74x2.37" vClass="passenger" length="6.74" width="2.37" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.94x2.21" vClass="passenger" length="6.94" width="2.21" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.36x2.38" vClass="passenger" length="7.36" width="2.38" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.61x2.44" vClass="passenger" length="7.61" width="2.44" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.13x2.24" vClass="passenger" length="8.13" width="2.24" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.99x2.31" vClass="passenger" length="8.99" width="2.31" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_9.04x2.52" vClass="passenger" length="9.04" width="2.52" minGap="0.5" guiShape="passenger"/>
    <vehicle id="79" type="veh_passenger_6.94x2.21" depart="0.0" departLane="0" departPos="48.52" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="100" type="veh_passenger_4.90x2.08" depart="0.0" departLane="0" departPos="47.71" departSpeed="0.00">
        <route edges="39"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="168" type="veh_passenger_5.21x1.92" depart="0.0" departLane="0" departPos="33.55" departSpeed="0.00">
        <route edges="38"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="234" type="veh_passenger_5.15x2.11" depart="0.0" departLane="0" departPos="33.80" departSpeed="0.00">
        <route edges="39"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="479" type="cyc_bicycle_1.66x0.75" depart="0.0" departLane="0" departPos="60.26" departSpeed="1.16">
        <route edges="40 45"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="495" type="veh_passenger_5.20x1.93" depart="0.0" departLane="0" departPos="33.00" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="566" type="veh_passenger_5.32x1.96" depart="0.0" departLane="0" departPos="22.57" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="617" type="veh_passenger_4.53x1.91" depart="0.0" departLane="0" departPos="25.27" departSpeed="0.00">
        <route edges="38"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="748" type="veh_passenger_4.70x1.99" depart="0.0" departLane="0" departPos="19.86" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="801" type="veh_passenger_4.95x2.07" depart="0.0" departLane="0" departPos="40.01" departSpeed="2.54">
        <route edges="42"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="890" type="veh_passenger_4.51x2.04" depart="0.0" departLane="0" departPos="59.50" departSpeed="3.65">
        <route edges="42 41"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="896" type="veh_passenger_4.18x1.95" depart="0.0" departLane="0" departPos="51.56" departSpeed="0.00">
        <route edges="42"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="1048" type="veh_passenger_5.15x1.93" depart="0.0" departLane="0" departPos="8.82" departSpeed="9.76">
        <route edges="41"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="1117" type="veh_passenger_4.21x2.09" depart="0.0" departLane="0" departPos="41.07" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="1256" type="veh_passenger_7.61x2.44" depart="0.0" departLane="0" departPos="7.72" departSpeed="10.84">
        <route edges="39"/>
        <param key="womd_track_index" value="20"/>
    </vehicle>
    <vehicle id="1292" type="veh_passenger_9.04x2.52" depart="0.0" departLane="0" departPos="40.02" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="21"/>
    </vehicle>
    <vehicle id="1313" type="veh_passenger_5.27x1.82" depart="0.0" departLane="0" departPos="9.81" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="22"/>
    </vehicle>
    <vehicle id="1321" type="veh_passenger_4.57x1.88" depart="0.0" departLane="0" departPos="48.50" departSpeed="0.00">
        <route edges="44"/>
        <param key="womd_track_index" value="23"/>
    </vehicle>
    <vehicle id="1425" type="veh_passenger_4.56x2.03" depart="0.0" departLane="0" departPos="35.78" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="24"/>
    </vehicle>
    <vehicle id="1596" type="veh_passenger_5.04x2.04" depart="0.0" departLane="0" departPos="48.97" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="26"/>
    </vehicle>
    <vehicle id="1611" type="cyc_bicycle_1.84x0.74" depart="0.0" departLane="0" departPos="26.32" departSpeed="5.68">
        <route edges="38"/>
        <param key="womd_track_index" value="27"/>
    </vehicle>
    <vehicle id="1637" type="veh_passenger_4.33x1.84" depart="0.0" departLane="0" departPos="51.41" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="28"/>
    </vehicle>
    <vehicle id="1658" type="veh_passenger_4.20x1.93" depart="0.0" departLane="0" departPos="58.74" departSpeed="5.29">
        <route edges="38 41"/>
        <param key="womd_track_index" value="29"/>
    </vehicle>
    <vehicle id="1682" type="ped_ignoring_0.62x0.82" depart="0.0" departLane="0" departPos="1.85" departSpeed="0.00">
        <route edges="39"/>
        <param key="womd_track_index" value="30"/>
    </vehicle>
    <vehicle id="1714" type="veh_passenger_5.36x2.10" depart="0.0" departLane="0" departPos="24.25" departSpeed="7.87">
        <route edges="44"/>
        <param key="womd_track_index" value="31"/>
    </vehicle>
    <vehicle id="1731" type="veh_passenger_5.15x1.95" depart="0.0" departLane="0" departPos="26.02" departSpeed="0.00">
        <route edges="42"/>
        <param key="womd_track_index" value="32"/>
    </vehicle>
    <vehicle id="1739" type="veh_passenger_5.11x1.96" depart="0.0" departLane="0" departPos="18.66" departSpeed="0.00">
        <route edges="42"/>
        <param key="womd_track_index" value="33"/>
    </vehicle>
    <vehicle id="1741" type="veh_passenger_4.46x2.12" depart="0.0" departLane="0" departPos="45.64" departSpeed="0.00">
        <route edges="42"/>
        <param key="womd_track_index" value="34"/>
    </vehicle>
    <vehicle id="1820" type="veh_passenger_5.27x1.96" depart="0.0" departLane="0" departPos="4.13" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="35"/>
    </vehicle>
    <vehicle id="1929" type="veh_passenger_4.15x2.12" depart="0.0" departLane="0" departPos="13.25" departSpeed="0.00">
        <route edges="44"/>
        <param key="womd_track_index" value="36"/>
    </vehicle>
    <vehicle id="1947" type="veh_passenger_4.39x2.01" depart="0.0" departLane="0" departPos="47.76" departSpeed="0.00">
        <route edges="45"/>
        <param key="womd_track_index" value="37"/>
    </vehicle>
    <vehicle id="1983" type="veh_passenger_5.18x2.02" depart="0.0" departLane="0" departPos="24.05" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="39"/>
    </vehicle>
    <vehicle id="2072" type="veh_passenger_8.13x2.24" depart="0.0" departLane="0" departPos="39.61" departSpeed="0.00">
        <route edges="45"/>
        <param key="womd_track_index" value="40"/>
    </vehicle>
    <vehicle id="2094" type="veh_passenger_5.33x1.82" depart="0.0" departLane="0" departPos="39.83" departSpeed="0.00">
        <route edges="42"/>
        <param key="womd_track_index" value="41"/>
    </vehicle>
    <vehicle id="2126" type="veh_passenger_4.36x1.96" depart="0.0" departLane="0" departPos="22.50" departSpeed="0.00">
        <route edges="38"/>
        <param key="womd_track_index" value="42"/>
    </vehicle>
    <vehicle id="2134" type="veh_passenger_5.25x2.14" depart="0.0" departLane="0" departPos="7.03" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="43"/>
    </vehicle>
    <vehicle id="2181" type="veh_passenger_4.74x2.04" depart="0.0" departLane="0" departPos="56.24" departSpeed="0.00">
        <route edges="39"/>
        <param key="womd_track_index" value="44"/>
    </vehicle>
    <vehicle id="2244" type="ped_ignoring_0.54x0.58" depart="0.0" departLane="0" departPos="60.26" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="45"/>
    </vehicle>
    <vehicle id="2312" type="veh_passenger_4.56x2.13" depart="0.0" departLane="0" departPos="53.44" departSpeed="0.00">
        <route edges="39"/>
        <param key="womd_track_index" value="46"/>
    </vehicle>
    <vehicle id="2329" type="veh_passenger_4.46x2.08" depart="0.0" departLane="0" departPos="30.67" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="48"/>
    </vehicle>
    <vehicle id="2393" type="ped_ignoring_0.64x0.61" depart="0.0" departLane="0" departPos="60.26" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="49"/>
    </vehicle>
    <vehicle id="2399" type="veh_passenger_4.77x1.95" depart="0.0" departLane="0" departPos="25.45" departSpeed="0.00">
        <route edges="39"/>
        <param key="womd_track_index" value="50"/>
    </vehicle>
    <vehicle id="2400" type="ped_ignoring_0.65x0.74" depart="0.0" departLane="0" departPos="60.26" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="51"/>
    </vehicle>
    <vehicle id="2423" type="veh_passenger_8.99x2.31" depart="0.0" departLane="0" departPos="46.51" departSpeed="5.87">
        <route edges="44 39"/>
        <param key="womd_track_index" value="52"/>
    </vehicle>
    <vehicle id="2461" type="veh_passenger_4.80x1.82" depart="0.0" departLane="0" departPos="43.67" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="53"/>
    </vehicle>
    <vehicle id="2504" type="veh_passenger_5.38x1.93" depart="0.0" departLane="0" departPos="3.52" departSpeed="0.00">
        <route edges="38"/>
        <param key="womd_track_index" value="54"/>
    </vehicle>
    <vehicle id="2531" type="ped_ignoring_0.71x0.73" depart="0.0" departLane="0" departPos="61.20" departSpeed="0.00">
        <route edges="44"/>
        <param key="womd_track_index" value="55"/>
    </vehicle>
    <vehicle id="2575" type="veh_passenger_4.50x2.05" depart="0.0" departLane="0" departPos="21.28" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="56"/>
    </vehicle>
    <vehicle id="2631" type="veh_passenger_4.71x1.87" depart="0.0" departLane="0" departPos="42.87" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="57"/>
    </vehicle>
    <vehicle id="2699" type="veh_passenger_5.10x1.80" depart="0.0" departLane="0" departPos="14.23" departSpeed="0.00">
        <route edges="38"/>
        <param key="womd_track_index" value="58"/>
    </vehicle>
    <vehicle id="2781" type="veh_passenger_4.93x1.94" depart="0.0" departLane="0" departPos="33.24" departSpeed="0.00">
        <route edges="42"/>
        <param key="womd_track_index" value="59"/>
    </vehicle>
    <vehicle id="2878" type="veh_passenger_5.35x2.09" depart="0.0" departLane="0" departPos="54.34" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="62"/>
    </vehicle>
    <vehicle id="2968" type="veh_passenger_4.97x1.98" depart="0.0" departLane="0" departPos="27.99" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="63"/>
    </vehicle>
    <vehicle id="2987" type="veh_passenger_5.10x1.94" depart="0.0" departLane="0" departPos="41.41" departSpeed="11.18">
        <route edges="41"/>
        <param key="womd_track_index" value="64"/>
    </vehicle>
    <vehicle id="3024" type="veh_passenger_5.28x1.97" depart="0.0" departLane="0" departPos="25.09" departSpeed="0.00">
        <route edges="45"/>
        <param key="womd_track_index" value="65"/>
    </vehicle>
    <vehicle id="3091" type="veh_passenger_4.20x1.91" depart="0.0" departLane="0" departPos="25.30" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="66"/>
    </vehicle>
    <vehicle id="3112" type="veh_passenger_4.15x1.97" depart="0.0" departLane="0" departPos="31.00" departSpeed="0.00">
        <route edges="44"/>
        <param key="womd_track_index" value="67"/>
    </vehicle>
    <vehicle id="3172" type="veh_passenger_7.36x2.38" depart="0.0" departLane="0" departPos="22.48" departSpeed="0.00">
        <route edges="39"/>
        <param key="womd_track_index" value="68"/>
    </vehicle>
    <vehicle id="3181" type="veh_passenger_4.55x1.99" depart="0.0" departLane="0" departPos="15.31" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="69"/>
    </vehicle>
    <vehicle id="3207" type="ped_ignoring_0.81x0.56" depart="0.0" departLane="0" departPos="60.26" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="71"/>
    </vehicle>
    <vehicle id="3220" type="veh_passenger_4.47x1.85" depart="0.0" departLane="0" departPos="54.00" departSpeed="2.43">
        <route edges="40"/>
        <param key="womd_track_index" value="72"/>
    </vehicle>
    <vehicle id="3295" type="ped_ignoring_0.89x0.88" depart="0.0" departLane="0" departPos="0.79" departSpeed="0.00">
        <route edges="39"/>
        <param key="womd_track_index" value="73"/>
    </vehicle>
    <vehicle id="3307" type="veh_passenger_4.94x1.91" depart="0.0" departLane="0" departPos="45.58" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="74"/>
    </vehicle>
    <vehicle id="3465" type="veh_passenger_5.16x2.02" depart="0.0" departLane="0" departPos="19.69" departSpeed="0.00">
        <route edges="38"/>
        <param key="womd_track_index" value="76"/>
    </vehicle>
    <vehicle id="3494" type="veh_passenger_4.42x1.93" depart="0.0" departLane="0" departPos="50.59" departSpeed="0.00">
        <route edges="39"/>
        <param key="womd_track_index" value="77"/>
    </vehicle>
    <vehicle id="3554" type="veh_passenger_5.00x1.94" depart="0.0" departLane="0" departPos="42.70" departSpeed="0.00">
        <route edges="44"/>
        <param key="womd_track_index" value="79"/>
    </vehicle>
    <vehicle id="3559" type="veh_passenger_4.93x2.00" depart="0.0" departLane="0" departPos="36.73" departSpeed="0.00">
        <route edges="39"/>
        <param key="womd_track_index" value="80"/>
    </vehicle>
    <vehicle id="3606" type="veh_passenger_5.05x2.01" depart="0.0" departLane="0" departPos="0.70" departSpeed="0.00">
        <route edges="44"/>
        <param key="womd_track_index" value="83"/>
    </vehicle>
    <vehicle id="3636" type="veh_passenger_4.21x2.10" depart="0.0" departLane="0" departPos="19.07" departSpeed="0.00">
        <route edges="45"/>
        <param key="womd_track_index" value="84"/>
    </vehicle>
    <vehicle id="3677" type="veh_passenger_4.90x1.87" depart="0.0" departLane="0" departPos="46.26" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="85"/>
    </vehicle>
    <vehicle id="3678" type="veh_passenger_5.13x2.11" depart="0.0" departLane="0" departPos="20.60" departSpeed="7.26">
        <route edges="42"/>
        <param key="womd_track_index" value="86"/>
    </vehicle>
    <vehicle id="3703" type="veh_passenger_5.26x1.84" depart="0.0" departLane="0" departPos="17.11" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="87"/>
    </vehicle>
    <vehicle id="3705" type="veh_passenger_4.19x2.04" depart="0.0" departLane="0" departPos="55.80" departSpeed="3.96">
        <route edges="38 43"/>
        <param key="womd_track_index" value="88"/>
    </vehicle>
    <vehicle id="3887" type="veh_passenger_4.64x1.93" depart="0.0" departLane="0" departPos="44.91" departSpeed="0.00">
        <route edges="39"/>
        <param key="womd_track_index" value="90"/>
    </vehicle>
    <vehicle id="3927" type="veh_passenger_4.14x1.81" depart="0.0" departLane="0" departPos="19.06" departSpeed="0.00">
        <route edges="44"/>
        <param key="womd_track_index" value="91"/>
    </vehicle>
    <vehicle id="4085" type="veh_passenger_4.61x1.80" depart="0.0" departLane="0" departPos="30.76" departSpeed="0.00">
        <route edges="38"/>
        <param key="womd_track_index" value="92"/>
    </vehicle>
    <vehicle id="4208" type="veh_passenger_4.42x1.95" depart="0.0" departLane="0" departPos="11.72" departSpeed="0.00">
        <route edges="38"/>
        <param key="womd_track_index" value="94"/>
    </vehicle>
    <vehicle id="4239" type="veh_passenger_4.43x2.08" depart="0.0" departLane="0" departPos="36.86" departSpeed="0.00">
        <route edges="44"/>
        <param key="womd_track_index" value="95"/>
    </vehicle>
    <vehicle id="4246" type="veh_passenger_4.49x1.90" depart="0.0" departLane="0" departPos="14.29" departSpeed="0.00">
        <route edges="39"/>
        <param key="womd_track_index" value="96"/>
    </vehicle>
    <vehicle id="4288" type="cyc_bicycle_1.84x0.80" depart="0.0" departLane="0" departPos="57.45" departSpeed="4.92">
        <route edges="44 41"/>
        <param key="womd_track_index" value="97"/>
    </vehicle>
    <vehicle id="4366" type="veh_passenger_5.33x2.01" depart="0.0" departLane="0" departPos="14.36" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="99"/>
    </vehicle>
    <vehicle id="4416" type="veh_passenger_4.90x2.05" depart="0.0" departLane="0" departPos="49.95" departSpeed="2.74">
        <route edges="42"/>
        <param key="womd_track_index" value="100"/>
    </vehicle>
    <vehicle id="4427" type="veh_passenger_4.58x1.85" depart="0.0" departLane="0" departPos="13.27" departSpeed="0.00">
        <route edges="45"/>
        <param key="womd_track_index" value="102"/>
    </vehicle>
    <vehicle id="4523" type="veh_passenger_6.74x2.37" depart="0.0" departLane="0" departPos="41.91" departSpeed="0.00">
        <route edges="38"/>
        <param key="womd_track_index" value="105"/>
    </vehicle>
    <vehicle id="4557" type="veh_passenger_5.32x2.06" depart="0.0" departLane="0" departPos="64.73" departSpeed="4.87">
        <route edges="42 45"/>
        <param key="womd_track_index" value="106"/>
    </vehicle>
    <vehicle id="4611" type="veh_passenger_5.09x2.10" depart="0.0" departLane="0" departPos="60.42" departSpeed="0.00">
        <route edges="45"/>
        <param key="womd_track_index" value="107"/>
    </vehicle>
    <vehicle id="4867" type="veh_passenger_4.52x2.03" depart="0.0" departLane="0" departPos="12.50" departSpeed="0.00">
        <route edges="40"/>
        <param key="womd_track_index" value="110"/>
    </vehicle>
    <vehicle id="4938" type="veh_passenger_4.69x1.89" depart="0.0" departLane="0" departPos="16.98" departSpeed="0.00">
        <route edges="39"/>
        <param key="womd_track_index" value="111"/>
    </vehicle>
    <vehicle id="4975" type="veh_passenger_4.74x1.89" depart="0.0" departLane="0" departPos="45.63" departSpeed="3.53">
        <route edges="38"/>
        <param key="womd_track_index" value="112"/>
    </vehicle>
    <vehicle id="1452" type="ped_ignoring_0.63x0.60" depart="0.2" departLane="0" departPos="1.81" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="25"/>
    </vehicle>
    <vehicle id="4333" type="veh_passenger_4.44x2.09" depart="0.2" departLane="0" departPos="4.54" departSpeed="10.39">
        <route edges="38"/>
        <param key="womd_track_index" value="98"/>
    </vehicle>
    <vehicle id="3543" type="veh_passenger_5.12x2.07" depart="0.4" departLane="0" departPos="5.22" departSpeed="9.60">
        <route edges="44"/>
        <param key="womd_track_index" value="78"/>
    </vehicle>
    <vehicle id="323" type="ped_ignoring_0.87x0.75" depart="0.7" departLane="0" departPos="48.38" departSpeed="0.00">
        <route edges="38"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="2841" type="ped_ignoring_0.90x0.71" depart="0.9" departLane="0" departPos="47.64" departSpeed="0.00">
        <route edges="38"/>
        <param key="womd_track_index" value="60"/>
    </vehicle>
    <vehicle id="4106" type="ped_ignoring_0.88x0.88" depart="1.0" departLane="0" departPos="49.14" departSpeed="0.00">
        <route edges="38"/>
        <param key="womd_track_index" value="93"/>
    </vehicle>
    <vehicle id="1956" type="ped_ignoring_0.75x0.73" depart="1.1" departLane="0" departPos="46.82" departSpeed="0.00">
        <route edges="38"/>
        <param key="womd_track_index" value="38"/>
    </vehicle>
    <vehicle id="3582" type="veh_passenger_5.21x1.96" depart="1.8" departLane="0" departPos="5.31" departSpeed="9.99">
        <route edges="42"/>
        <param key="womd_track_index" value="81"/>
    </vehicle>
    <vehicle id="1134" type="veh_passenger_4.90x2.05" depart="2.9" departLane="0" departPos="57.16" departSpeed="0.81">
        <route edges="42"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="3854" type="veh_passenger_5.12x2.07" depart="4.0" departLane="0" departPos="29.86" departSpeed="4.15">
        <route edges="44"/>
        <param key="womd_track_index" value="89"/>
    </vehicle>
    <vehicle id="871" type="ped_ignoring_0.62x0.78" depart="4.1" departLane="0" departPos="10.09" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="3183" type="ped_ignoring_0.61x0.77" depart="4.1" departLane="0" departPos="10.83" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="70"/>
    </vehicle>
    <vehicle id="3426" type="ped_ignoring_0.76x0.55" depart="4.4" departLane="0" departPos="12.41" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="75"/>
    </vehicle>
    <vehicle id="4822" type="ped_ignoring_0.76x0.72" depart="4.4" departLane="0" departPos="11.66" departSpeed="0.00">
        <route edges="41"/>
        <param key="womd_track_index" value="109"/>
    </vehicle>
    <vehicle id="304" type="veh_passenger_4.96x1.96" depart="4.9" departLane="0" departPos="5.06" departSpeed="11.18">
        <route edges="38"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="3589" type="ped_ignoring_0.63x0.80" depart="5.8" departLane="0" departPos="57.98" departSpeed="0.00">
        <route edges="42"/>
        <param key="womd_track_index" value="82"/>
    </vehicle>
    <vehicle id="202" type="veh_passenger_4.18x1.91" depart="6.0" departLane="0" departPos="4.28" departSpeed="11.17">
        <route edges="44"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="968" type="ped_ignoring_0.56x0.56" depart="6.2" departLane="0" departPos="2.97" departSpeed="0.00">
        <route edges="43"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="2843" type="ped_ignoring_0.87x0.76" depart="6.2" departLane="0" departPos="3.87" departSpeed="0.00">
        <route edges="43"/>
        <param key="womd_track_index" value="61"/>
    </vehicle>
    <vehicle id="4418" type="ped_ignoring_0.59x0.50" depart="6.2" departLane="0" departPos="4.48" departSpeed="0.00">
        <route edges="43"/>
        <param key="womd_track_index" value="101"/>
    </vehicle>
    <vehicle id="4480" type="ped_ignoring_0.84x0.53" depart="6.2" departLane="0" departPos="5.36" departSpeed="0.00">
        <route edges="43"/>
        <param key="womd_track_index" value="103"/>
    </vehicle>
    <vehicle id="2316" type="veh_passenger_5.01x1.81" depart="7.3" departLane="0" departPos="5.11" departSpeed="10.05">
        <route edges="42"/>
        <param key="womd_track_index" value="47"/>
    </vehicle>
    <vehicle id="4678" type="ped_ignoring_0.85x0.67" depart="7.5" departLane="0" departPos="6.87" departSpeed="0.00">
        <route edges="45"/>
        <param key="womd_track_index" value="108"/>
    </vehicle>
    <vehicle id="4508" type="veh_passenger_4.30x2.03" depart="7.7" departLane="0" departPos="4.40" departSpeed="10.49">
        <route edges="38"/>
        <param key="womd_track_index" value="104"/>
    </vehicle>
</routes>
