<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.60x0.85" vClass="bicycle" length="1.60" width="0.85" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.68x0.79" vClass="bicycle" length="1.68" width="0.79" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.73x0.71" vClass="bicycle" length="1.73" width="0.71" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.75x0.78" vClass="bicycle" length="1.75" width="0.78" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.79x0.90" vClass="bicycle" length="1.79" width="0.90" minGap="0.5" guiShape="bicycle"/>
    <vType id="ped_ignoring_0.50x0.66" vClass="ignoring" length="0.50" width="0.66" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.53x0.86" vClass="ignoring" length="0.53" width="0.86" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.54x0.75" vClass="ignoring" length="0.54" width="0.75" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.59x0.80" vClass="ignoring" length="0.59" width="0.80" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.63x0.76" vClass="ignoring" length="0.63" width="0.76" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.67x0.60" vClass="ignoring" length="0.67" width="0.60" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.69x0.88" vClass="ignoring" length="0.69" width="0.88" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.72x0.83" vClass="ignoring" length="0.72" width="0.83" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.74x0.68" vClass="ignoring" length="0.74" width="0.68" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.75x0.55" vClass="ignoring" length="0.75" width="0.55" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.78x0.79" vClass="ignoring" length="0.78" width="0.79" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.79x0.74" vClass="ignoring" length="0.79" width="0.74" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.80x0.84" vClass="ignoring" length="0.80" width="0.84" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.81x0.84" vClass="ignoring" length="0.81" width="0.84" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.86x0.74" vClass="ignoring" length="0.86" width="0.74" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="veh_passenger_4.11x1.92" vClass="passenger" length="4.11" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.12x1.81" vClass="passenger" length="4.12" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.12x1.97" vClass="passenger" length="4.12" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.19x1.96" vClass="passenger" length="4.19" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.20x2.13" vClass="passenger" length="4.20" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.21x1.99" vClass="passenger" length="4.21" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.24x1.88" vClass="passenger" length="4.24" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.24x2.14" vClass="passenger" length="4.24" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.25x1.82" vClass="passenger" length="4.25" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.26x1.96" vClass="passenger" length="4.26" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.27x1.89" vClass="passenger" length="4.27" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.30x1.93" vClass="passenger" length="4.30" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.35x1.96" vClass="passenger" length="4.35" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.35x2.05" vClass="passenger" length="4.35" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.35x2.12" vClass="passenger" length="4.35" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.37x2.07" vClass="passenger" length="4.37" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.38x2.12" vClass="passenger" length="4.38" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.42x1.92" vClass="passenger" length="4.42" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.43x1.96" vClass="passenger" length="4.43" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.48x1.86" vClass="passenger" length="4.48" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.50x2.07" vClass="passenger" length="4.50" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.53x1.95" vClass="passenger" length="4.53" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.53x2.07" vClass="passenger" length="4.53" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.58x2.00" vClass="passenger" length="4.58" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.59x2.11" vClass="passenger" length="4.59" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.61x1.82" vClass="passenger" length="4.61" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.62x2.13" vClass="passenger" length="4.62" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.65x2.08" vClass="passenger" length="4.65" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.67x1.85" vClass="passenger" length="4.67" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.67x1.87" vClass="passenger" length="4.67" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.68x2.03" vClass="passenger" length="4.68" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.69x1.90" vClass="passenger" length="4.69" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.69x1.95" vClass="passenger" length="4.69" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.71x2.11" vClass="passenger" length="4.71" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.73x1.86" vClass="passenger" length="4.73" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.73x2.13" vClass="passenger" length="4.73" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.80x1.99" vClass="passenger" length="4.80" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.81x1.91" vClass="passenger" length="4.81" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.84x1.88" vClass="passenger" length="4.84" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.87x2.12" vClass="passenger" length="4.87" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.88x1.99" vClass="passenger" length="4.88" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.88x2.00" vClass="passenger" length="4.88" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.93x1.86" vClass="passenger" length="4.93" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.94x1.81" vClass="passenger" length="4.94" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.94x2.05" vClass="passenger" length="4.94" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.96x2.02" vClass="passenger" length="4.96" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.97x1.84" vClass="passenger" length="4.97" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.00x2.14" vClass="passenger" length="5.00" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.02x1.80" vClass="passenger" length="5.02" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.04x1.85" vClass="passenger" length="5.04" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.05x1.81" vClass="passenger" length="5.05" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.07x2.03" vClass="passenger" length="5.07" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.08x1.95" vClass="passenger" length="5.08" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.08x2.07" vClass="passenger" length="5.08" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.10x1.80" vClass="passenger" length="5.10" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.10x2.04" vClass="passenger" length="5.10" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.11x1.89" vClass="passenger" length="5.11" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.12x2.04" vClass="passenger" length="5.12" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.13x1.97" vClass="passenger" length="5.13" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.19x1.87" vClass="passenger" length="5.19" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.19x1.91" vClass="passenger" length="5.19" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.21x2.14" vClass="passenger" length="5.21" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.23x2.02" vClass="passenger" length="5.23" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.26x1.93" vClass="passenger" length="5.26" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.26x1.98" vClass="passenger" length="5.26" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.27x2.08" vClass="passenger" length="5.27" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.28x2.04" vClass="passenger" length="5.28" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.29x1.97" vClass="passenger" length="5.29" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.30x2.14" vClass="passenger" length="5.30" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.31x2.09" vClass="passenger" length="5.31" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.33x1.91" vClass="passenger" length="5.33" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.36x1.82" vClass="passenger" length="5.36" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.36x2.09" vClass="passenger" length="5.36" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.36x2.15" vClass="passenger" length="5.36" width="2.15" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.55x2.26" vClass="passenger" length="6.55" width="2.26" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.94x2.51" vClass="passenger" length="6.94" width="2.51" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.10x2.57" vClass="passenger" length="7.10" width="2.57" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.15x2.27" vClass="passenger" length="7.15" width="2.27" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.44x2.52" vClass="passenger" length="7.44" width="2.52" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.71x2.21" vClass="passenger" length="7.71" width="2.21" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.22x2.27" vClass="passenger" length="8.22" width="2.27" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.49x2.36" vClass="passenger" length="8.49" width="2.36" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.78x2.33" vClass="passenger" length="8.78" width="2.33" minGap="0.5" guiShape="passenger"/>
    <vehicle id="53" type="veh_passenger_4.67x1.85" depart="0.0" departLane="0" departPos="32.59" departSpeed="0.44">
        <route edges="78"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="61" type="veh_passenger_5.13x1.97" depart="0.0" departLane="0" departPos="56.76" departSpeed="0.28">
        <route edges="69"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="70" type="veh_passenger_5.07x2.03" depart="0.0" departLane="0" departPos="10.79" departSpeed="0.00">
        <route edges="69"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="112" type="veh_passenger_4.43x1.96" depart="0.0" departLane="0" departPos="64.10" departSpeed="0.00">
        <route edges="68 79"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="136" type="veh_passenger_7.44x2.52" depart="0.0" departLane="0" departPos="11.79" departSpeed="0.00">
        <route edges="72"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="144" type="veh_passenger_7.71x2.21" depart="0.0" departLane="0" departPos="30.63" departSpeed="0.00">
        <route edges="78"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="173" type="veh_passenger_4.96x2.02" depart="0.0" departLane="0" departPos="47.55" departSpeed="0.20">
        <route edges="78"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="198" type="veh_passenger_8.22x2.27" depart="0.0" departLane="0" departPos="8.16" departSpeed="0.00">
        <route edges="78"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="281" type="ped_ignoring_0.80x0.84" depart="0.0" departLane="0" departPos="57.53" departSpeed="0.00">
        <route edges="75"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="313" type="veh_passenger_4.67x1.87" depart="0.0" departLane="0" departPos="20.92" departSpeed="0.00">
        <route edges="79"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="328" type="veh_passenger_4.73x2.13" depart="0.0" departLane="0" departPos="51.03" departSpeed="0.00">
        <route edges="78"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="329" type="veh_passenger_5.00x2.14" depart="0.0" departLane="0" departPos="51.64" departSpeed="0.02">
        <route edges="75"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="414" type="veh_passenger_4.62x2.13" depart="0.0" departLane="0" departPos="39.92" departSpeed="0.00">
        <route edges="79"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="437" type="veh_passenger_4.94x2.05" depart="0.0" departLane="0" departPos="56.88" departSpeed="0.31">
        <route edges="68"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="606" type="veh_passenger_4.30x1.93" depart="0.0" departLane="0" departPos="6.72" departSpeed="0.00">
        <route edges="75"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="836" type="veh_passenger_4.65x2.08" depart="0.0" departLane="0" departPos="62.41" departSpeed="1.28">
        <route edges="78 73"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="849" type="veh_passenger_5.08x2.07" depart="0.0" departLane="0" departPos="19.91" departSpeed="0.00">
        <route edges="77"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="972" type="veh_passenger_5.10x2.04" depart="0.0" departLane="0" departPos="12.60" departSpeed="0.00">
        <route edges="75"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="1062" type="veh_passenger_4.38x2.12" depart="0.0" departLane="0" departPos="27.29" departSpeed="0.00">
        <route edges="79"/>
        <param key="womd_track_index" value="20"/>
    </vehicle>
    <vehicle id="1096" type="veh_passenger_5.23x2.02" depart="0.0" departLane="0" departPos="3.91" departSpeed="11.18">
        <route edges="77"/>
        <param key="womd_track_index" value="21"/>
    </vehicle>
    <vehicle id="1229" type="veh_passenger_6.55x2.26" depart="0.0" departLane="0" departPos="40.06" departSpeed="0.00">
        <route edges="72"/>
        <param key="womd_track_index" value="23"/>
    </vehicle>
    <vehicle id="1308" type="veh_passenger_4.42x1.92" depart="0.0" departLane="0" departPos="38.30" departSpeed="0.00">
        <route edges="69"/>
        <param key="womd_track_index" value="24"/>
    </vehicle>
    <vehicle id="1499" type="veh_passenger_4.25x1.82" depart="0.0" departLane="0" departPos="65.96" departSpeed="3.98">
        <route edges="72 70"/>
        <param key="womd_track_index" value="27"/>
    </vehicle>
    <vehicle id="1638" type="veh_passenger_4.53x2.07" depart="0.0" departLane="0" departPos="67.59" departSpeed="5.84">
        <route edges="72 70"/>
        <param key="womd_track_index" value="28"/>
    </vehicle>
    <vehicle id="1656" type="veh_passenger_4.19x1.96" depart="0.0" departLane="0" departPos="42.34" departSpeed="0.00">
        <route edges="78"/>
        <param key="womd_track_index" value="29"/>
    </vehicle>
    <vehicle id="1667" type="veh_passenger_5.11x1.89" depart="0.0" departLane="0" departPos="54.02" departSpeed="0.00">
        <route edges="72"/>
        <param key="womd_track_index" value="30"/>
    </vehicle>
    <vehicle id="1686" type="veh_passenger_4.68x2.03" depart="0.0" departLane="0" departPos="50.81" departSpeed="0.00">
        <route edges="69"/>
        <param key="womd_track_index" value="31"/>
    </vehicle>
    <vehicle id="1802" type="veh_passenger_4.58x2.00" depart="0.0" departLane="0" departPos="64.10" departSpeed="0.00">
        <route edges="69 77"/>
        <param key="womd_track_index" value="32"/>
    </vehicle>
    <vehicle id="1892" type="veh_passenger_4.84x1.88" depart="0.0" departLane="0" departPos="25.88" departSpeed="0.00">
        <route edges="72"/>
        <param key="womd_track_index" value="34"/>
    </vehicle>
    <vehicle id="1993" type="veh_passenger_4.12x1.81" depart="0.0" departLane="0" departPos="47.16" departSpeed="0.00">
        <route edges="72"/>
        <param key="womd_track_index" value="35"/>
    </vehicle>
    <vehicle id="2005" type="veh_passenger_6.94x2.51" depart="0.0" departLane="0" departPos="39.32" departSpeed="0.00">
        <route edges="78"/>
        <param key="womd_track_index" value="37"/>
    </vehicle>
    <vehicle id="2063" type="veh_passenger_4.35x1.96" depart="0.0" departLane="0" departPos="19.82" departSpeed="0.00">
        <route edges="78"/>
        <param key="womd_track_index" value="38"/>
    </vehicle>
    <vehicle id="2071" type="cyc_bicycle_1.73x0.71" depart="0.0" departLane="0" departPos="34.49" departSpeed="4.72">
        <route edges="69"/>
        <param key="womd_track_index" value="40"/>
    </vehicle>
    <vehicle id="2127" type="veh_passenger_5.26x1.98" depart="0.0" departLane="0" departPos="52.58" departSpeed="11.18">
        <route edges="79"/>
        <param key="womd_track_index" value="42"/>
    </vehicle>
    <vehicle id="2193" type="ped_ignoring_0.75x0.55" depart="0.0" departLane="0" departPos="0.00" departSpeed="0.00">
        <route edges="77"/>
        <param key="womd_track_index" value="44"/>
    </vehicle>
    <vehicle id="2195" type="veh_passenger_4.94x1.81" depart="0.0" departLane="0" departPos="31.39" departSpeed="0.00">
        <route edges="69"/>
        <param key="womd_track_index" value="45"/>
    </vehicle>
    <vehicle id="2221" type="veh_passenger_4.24x2.14" depart="0.0" departLane="0" departPos="27.69" departSpeed="0.00">
        <route edges="78"/>
        <param key="womd_track_index" value="46"/>
    </vehicle>
    <vehicle id="2227" type="veh_passenger_5.36x2.09" depart="0.0" departLane="0" departPos="48.23" departSpeed="0.91">
        <route edges="69"/>
        <param key="womd_track_index" value="47"/>
    </vehicle>
    <vehicle id="2343" type="veh_passenger_8.78x2.33" depart="0.0" departLane="0" departPos="16.89" departSpeed="0.00">
        <route edges="78"/>
        <param key="womd_track_index" value="48"/>
    </vehicle>
    <vehicle id="2405" type="veh_passenger_5.26x1.93" depart="0.0" departLane="0" departPos="13.80" departSpeed="0.00">
        <route edges="79"/>
        <param key="womd_track_index" value="49"/>
    </vehicle>
    <vehicle id="2467" type="veh_passenger_4.11x1.92" depart="0.0" departLane="0" departPos="7.43" departSpeed="10.58">
        <route edges="68"/>
        <param key="womd_track_index" value="50"/>
    </vehicle>
    <vehicle id="2529" type="veh_passenger_4.24x1.88" depart="0.0" departLane="0" departPos="50.70" departSpeed="0.00">
        <route edges="77"/>
        <param key="womd_track_index" value="52"/>
    </vehicle>
    <vehicle id="2558" type="veh_passenger_5.28x2.04" depart="0.0" departLane="0" departPos="16.05" departSpeed="8.77">
        <route edges="69"/>
        <param key="womd_track_index" value="53"/>
    </vehicle>
    <vehicle id="2791" type="veh_passenger_7.15x2.27" depart="0.0" departLane="0" departPos="10.86" departSpeed="10.45">
        <route edges="76"/>
        <param key="womd_track_index" value="54"/>
    </vehicle>
    <vehicle id="2837" type="veh_passenger_5.29x1.97" depart="0.0" departLane="0" departPos="36.25" departSpeed="0.00">
        <route edges="78"/>
        <param key="womd_track_index" value="55"/>
    </vehicle>
    <vehicle id="2838" type="veh_passenger_4.93x1.86" depart="0.0" departLane="0" departPos="24.99" departSpeed="0.00">
        <route edges="78"/>
        <param key="womd_track_index" value="56"/>
    </vehicle>
    <vehicle id="2888" type="veh_passenger_4.97x1.84" depart="0.0" departLane="0" departPos="48.22" departSpeed="0.00">
        <route edges="78"/>
        <param key="womd_track_index" value="57"/>
    </vehicle>
    <vehicle id="2910" type="veh_passenger_5.27x2.08" depart="0.0" departLane="0" departPos="46.31" departSpeed="0.00">
        <route edges="79"/>
        <param key="womd_track_index" value="58"/>
    </vehicle>
    <vehicle id="2948" type="veh_passenger_7.10x2.57" depart="0.0" departLane="0" departPos="44.16" departSpeed="0.00">
        <route edges="75"/>
        <param key="womd_track_index" value="59"/>
    </vehicle>
    <vehicle id="3026" type="veh_passenger_4.21x1.99" depart="0.0" departLane="0" departPos="33.47" departSpeed="0.00">
        <route edges="79"/>
        <param key="womd_track_index" value="60"/>
    </vehicle>
    <vehicle id="3093" type="veh_passenger_4.35x2.05" depart="0.0" departLane="0" departPos="24.83" departSpeed="0.00">
        <route edges="69"/>
        <param key="womd_track_index" value="61"/>
    </vehicle>
    <vehicle id="3127" type="veh_passenger_4.71x2.11" depart="0.0" departLane="0" departPos="24.94" departSpeed="0.00">
        <route edges="75"/>
        <param key="womd_track_index" value="62"/>
    </vehicle>
    <vehicle id="3186" type="ped_ignoring_0.74x0.68" depart="0.0" departLane="0" departPos="58.39" departSpeed="0.00">
        <route edges="75"/>
        <param key="womd_track_index" value="63"/>
    </vehicle>
    <vehicle id="3351" type="cyc_bicycle_1.75x0.78" depart="0.0" departLane="0" departPos="11.16" departSpeed="5.57">
        <route edges="73"/>
        <param key="womd_track_index" value="65"/>
    </vehicle>
    <vehicle id="3354" type="veh_passenger_5.10x1.80" depart="0.0" departLane="0" departPos="56.93" departSpeed="2.95">
        <route edges="72"/>
        <param key="womd_track_index" value="66"/>
    </vehicle>
    <vehicle id="3392" type="ped_ignoring_0.86x0.74" depart="0.0" departLane="0" departPos="0.00" departSpeed="0.00">
        <route edges="73"/>
        <param key="womd_track_index" value="67"/>
    </vehicle>
    <vehicle id="3398" type="veh_passenger_5.31x2.09" depart="0.0" departLane="0" departPos="18.83" departSpeed="0.00">
        <route edges="75"/>
        <param key="womd_track_index" value="68"/>
    </vehicle>
    <vehicle id="3426" type="veh_passenger_4.81x1.91" depart="0.0" departLane="0" departPos="33.14" departSpeed="5.67">
        <route edges="68"/>
        <param key="womd_track_index" value="69"/>
    </vehicle>
    <vehicle id="3465" type="veh_passenger_5.33x1.91" depart="0.0" departLane="0" departPos="18.10" departSpeed="0.00">
        <route edges="69"/>
        <param key="womd_track_index" value="70"/>
    </vehicle>
    <vehicle id="3499" type="veh_passenger_4.88x1.99" depart="0.0" departLane="0" departPos="48.52" departSpeed="0.01">
        <route edges="74"/>
        <param key="womd_track_index" value="71"/>
    </vehicle>
    <vehicle id="3568" type="ped_ignoring_0.53x0.86" depart="0.0" departLane="0" departPos="58.51" departSpeed="0.00">
        <route edges="75"/>
        <param key="womd_track_index" value="72"/>
    </vehicle>
    <vehicle id="3597" type="veh_passenger_5.12x2.04" depart="0.0" departLane="0" departPos="13.24" departSpeed="0.00">
        <route edges="77"/>
        <param key="womd_track_index" value="73"/>
    </vehicle>
    <vehicle id="3679" type="ped_ignoring_0.72x0.83" depart="0.0" departLane="0" departPos="0.00" departSpeed="0.00">
        <route edges="73"/>
        <param key="womd_track_index" value="74"/>
    </vehicle>
    <vehicle id="3689" type="veh_passenger_4.59x2.11" depart="0.0" departLane="0" departPos="1.17" departSpeed="0.00">
        <route edges="75"/>
        <param key="womd_track_index" value="75"/>
    </vehicle>
    <vehicle id="3765" type="veh_passenger_5.05x1.81" depart="0.0" departLane="0" departPos="44.96" departSpeed="0.00">
        <route edges="77"/>
        <param key="womd_track_index" value="77"/>
    </vehicle>
    <vehicle id="3778" type="veh_passenger_4.73x1.86" depart="0.0" departLane="0" departPos="3.70" departSpeed="0.00">
        <route edges="69"/>
        <param key="womd_track_index" value="78"/>
    </vehicle>
    <vehicle id="3800" type="veh_passenger_4.48x1.86" depart="0.0" departLane="0" departPos="39.98" departSpeed="0.10">
        <route edges="78"/>
        <param key="womd_track_index" value="79"/>
    </vehicle>
    <vehicle id="3817" type="veh_passenger_5.04x1.85" depart="0.0" departLane="0" departPos="58.51" departSpeed="0.01">
        <route edges="74 70"/>
        <param key="womd_track_index" value="80"/>
    </vehicle>
    <vehicle id="3844" type="veh_passenger_5.21x2.14" depart="0.0" departLane="0" departPos="47.80" departSpeed="1.80">
        <route edges="72"/>
        <param key="womd_track_index" value="81"/>
    </vehicle>
    <vehicle id="3955" type="veh_passenger_5.19x1.87" depart="0.0" departLane="0" departPos="26.36" departSpeed="0.00">
        <route edges="77"/>
        <param key="womd_track_index" value="82"/>
    </vehicle>
    <vehicle id="4061" type="veh_passenger_4.87x2.12" depart="0.0" departLane="0" departPos="13.91" departSpeed="0.00">
        <route edges="78"/>
        <param key="womd_track_index" value="83"/>
    </vehicle>
    <vehicle id="4103" type="veh_passenger_4.26x1.96" depart="0.0" departLane="0" departPos="56.79" departSpeed="0.00">
        <route edges="77"/>
        <param key="womd_track_index" value="84"/>
    </vehicle>
    <vehicle id="4223" type="veh_passenger_5.19x1.91" depart="0.0" departLane="0" departPos="39.19" departSpeed="0.95">
        <route edges="72"/>
        <param key="womd_track_index" value="85"/>
    </vehicle>
    <vehicle id="4305" type="veh_passenger_4.69x1.90" depart="0.0" departLane="0" departPos="14.17" departSpeed="9.55">
        <route edges="74"/>
        <param key="womd_track_index" value="87"/>
    </vehicle>
    <vehicle id="4479" type="ped_ignoring_0.59x0.80" depart="0.0" departLane="0" departPos="0.00" departSpeed="0.00">
        <route edges="73"/>
        <param key="womd_track_index" value="90"/>
    </vehicle>
    <vehicle id="4494" type="ped_ignoring_0.67x0.60" depart="0.0" departLane="0" departPos="0.00" departSpeed="0.00">
        <route edges="77"/>
        <param key="womd_track_index" value="91"/>
    </vehicle>
    <vehicle id="4499" type="veh_passenger_5.02x1.80" depart="0.0" departLane="0" departPos="58.99" departSpeed="0.00">
        <route edges="79"/>
        <param key="womd_track_index" value="92"/>
    </vehicle>
    <vehicle id="4562" type="veh_passenger_8.49x2.36" depart="0.0" departLane="0" departPos="45.28" departSpeed="0.00">
        <route edges="78"/>
        <param key="womd_track_index" value="93"/>
    </vehicle>
    <vehicle id="4579" type="veh_passenger_5.30x2.14" depart="0.0" departLane="0" departPos="55.58" departSpeed="0.56">
        <route edges="78"/>
        <param key="womd_track_index" value="94"/>
    </vehicle>
    <vehicle id="4649" type="cyc_bicycle_1.79x0.90" depart="0.0" departLane="0" departPos="25.53" departSpeed="4.72">
        <route edges="75"/>
        <param key="womd_track_index" value="96"/>
    </vehicle>
    <vehicle id="4650" type="veh_passenger_4.50x2.07" depart="0.0" departLane="0" departPos="38.02" departSpeed="4.17">
        <route edges="74"/>
        <param key="womd_track_index" value="97"/>
    </vehicle>
    <vehicle id="4753" type="veh_passenger_4.37x2.07" depart="0.0" departLane="0" departPos="30.68" departSpeed="0.00">
        <route edges="75"/>
        <param key="womd_track_index" value="100"/>
    </vehicle>
    <vehicle id="4782" type="veh_passenger_4.20x2.13" depart="0.0" departLane="0" departPos="48.39" departSpeed="1.03">
        <route edges="68"/>
        <param key="womd_track_index" value="101"/>
    </vehicle>
    <vehicle id="4867" type="veh_passenger_4.12x1.97" depart="0.0" departLane="0" departPos="38.72" departSpeed="0.00">
        <route edges="77"/>
        <param key="womd_track_index" value="102"/>
    </vehicle>
    <vehicle id="4886" type="veh_passenger_4.61x1.82" depart="0.0" departLane="0" departPos="36.61" departSpeed="0.00">
        <route edges="75"/>
        <param key="womd_track_index" value="103"/>
    </vehicle>
    <vehicle id="4950" type="veh_passenger_4.88x2.00" depart="0.0" departLane="0" departPos="11.14" departSpeed="0.00">
        <route edges="78"/>
        <param key="womd_track_index" value="104"/>
    </vehicle>
    <vehicle id="4999" type="veh_passenger_4.35x2.12" depart="0.0" departLane="0" departPos="58.51" departSpeed="0.03">
        <route edges="75 71"/>
        <param key="womd_track_index" value="105"/>
    </vehicle>
    <vehicle id="4424" type="ped_ignoring_0.63x0.76" depart="0.6" departLane="0" departPos="3.28" departSpeed="0.00">
        <route edges="73"/>
        <param key="womd_track_index" value="89"/>
    </vehicle>
    <vehicle id="2066" type="ped_ignoring_0.78x0.79" depart="0.8" departLane="0" departPos="4.10" departSpeed="0.00">
        <route edges="73"/>
        <param key="womd_track_index" value="39"/>
    </vehicle>
    <vehicle id="2497" type="ped_ignoring_0.69x0.88" depart="0.8" departLane="0" departPos="2.56" departSpeed="0.00">
        <route edges="73"/>
        <param key="womd_track_index" value="51"/>
    </vehicle>
    <vehicle id="697" type="ped_ignoring_0.54x0.75" depart="1.1" departLane="0" departPos="2.20" departSpeed="0.00">
        <route edges="71"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="1369" type="veh_passenger_4.88x1.99" depart="1.9" departLane="0" departPos="51.04" departSpeed="0.39">
        <route edges="74"/>
        <param key="womd_track_index" value="25"/>
    </vehicle>
    <vehicle id="3262" type="veh_passenger_7.15x2.27" depart="2.0" departLane="0" departPos="31.54" departSpeed="10.45">
        <route edges="76"/>
        <param key="womd_track_index" value="64"/>
    </vehicle>
    <vehicle id="2072" type="ped_ignoring_0.50x0.66" depart="2.1" departLane="0" departPos="57.22" departSpeed="0.00">
        <route edges="75"/>
        <param key="womd_track_index" value="41"/>
    </vehicle>
    <vehicle id="4400" type="ped_ignoring_0.81x0.84" depart="2.4" departLane="0" departPos="4.47" departSpeed="0.00">
        <route edges="71"/>
        <param key="womd_track_index" value="88"/>
    </vehicle>
    <vehicle id="382" type="veh_passenger_4.27x1.89" depart="2.5" departLane="0" departPos="4.37" departSpeed="9.99">
        <route edges="74"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="1494" type="ped_ignoring_0.79x0.74" depart="2.7" departLane="0" departPos="5.21" departSpeed="0.00">
        <route edges="71"/>
        <param key="womd_track_index" value="26"/>
    </vehicle>
    <vehicle id="4700" type="veh_passenger_4.53x2.07" depart="3.4" departLane="0" departPos="7.73" departSpeed="9.06">
        <route edges="70"/>
        <param key="womd_track_index" value="98"/>
    </vehicle>
    <vehicle id="3749" type="veh_passenger_5.08x1.95" depart="4.2" departLane="0" departPos="5.18" departSpeed="11.18">
        <route edges="72"/>
        <param key="womd_track_index" value="76"/>
    </vehicle>
    <vehicle id="4254" type="veh_passenger_4.69x1.95" depart="4.2" departLane="0" departPos="4.79" departSpeed="11.18">
        <route edges="69"/>
        <param key="womd_track_index" value="86"/>
    </vehicle>
    <vehicle id="2161" type="cyc_bicycle_1.68x0.79" depart="4.4" departLane="0" departPos="1.78" departSpeed="4.72">
        <route edges="69"/>
        <param key="womd_track_index" value="43"/>
    </vehicle>
    <vehicle id="1999" type="veh_passenger_5.36x2.15" depart="4.8" departLane="0" departPos="5.45" departSpeed="10.27">
        <route edges="75"/>
        <param key="womd_track_index" value="36"/>
    </vehicle>
    <vehicle id="1813" type="cyc_bicycle_1.60x0.85" depart="6.1" departLane="0" departPos="1.70" departSpeed="5.01">
        <route edges="69"/>
        <param key="womd_track_index" value="33"/>
    </vehicle>
    <vehicle id="4750" type="veh_passenger_4.80x1.99" depart="6.4" departLane="0" departPos="4.90" departSpeed="11.18">
        <route edges="78"/>
        <param key="womd_track_index" value="99"/>
    </vehicle>
    <vehicle id="4613" type="veh_passenger_5.36x1.82" depart="7.4" departLane="0" departPos="5.46" departSpeed="11.18">
        <route edges="68"/>
        <param key="womd_track_index" value="95"/>
    </vehicle>
    <vehicle id="1177" type="veh_passenger_4.53x1.95" depart="8.3" departLane="0" departPos="4.63" departSpeed="10.99">
        <route edges="72"/>
        <param key="womd_track_index" value="22"/>
    </vehicle>
</routes>
