<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="ped_ignoring_0.63x0.73" vClass="ignoring" length="0.63" width="0.73" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.65x0.55" vClass="ignoring" length="0.65" width="0.55" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.76x0.74" vClass="ignoring" length="0.76" width="0.74" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.80x0.58" vClass="ignoring" length="0.80" width="0.58" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="veh_passenger_4.27x1.86" vClass="passenger" length="4.27" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.44x1.81" vClass="passenger" length="4.44" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.47x2.05" vClass="passenger" length="4.47" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.59x1.92" vClass="passenger" length="4.59" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.64x1.94" vClass="passenger" length="4.64" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.66x1.83" vClass="passenger" length="4.66" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.68x2.12" vClass="passenger" length="4.68" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.70x1.90" vClass="passenger" length="4.70" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.87x2.03" vClass="passenger" length="4.87" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.96x2.00" vClass="passenger" length="4.96" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.98x1.87" vClass="passenger" length="4.98" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.03x2.04" vClass="passenger" length="5.03" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.09x1.97" vClass="passenger" length="5.09" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.12x1.80" vClass="passenger" length="5.12" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.13x2.08" vClass="passenger" length="5.13" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.37x1.86" vClass="passenger" length="5.37" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.38x2.02" vClass="passenger" length="5.38" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vehicle id="1208" type="veh_passenger_4.68x2.12" depart="0.0" departLane="0" departPos="75.58" departSpeed="4.43">
        <route edges="170 175"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="1347" type="veh_passenger_4.87x2.03" depart="0.0" departLane="0" departPos="6.64" departSpeed="11.98">
        <route edges="175"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="1739" type="veh_passenger_5.38x2.02" depart="0.0" departLane="0" departPos="56.85" departSpeed="4.52">
        <route edges="174 171"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="1834" type="veh_passenger_5.13x2.08" depart="0.0" departLane="0" departPos="6.56" departSpeed="13.33">
        <route edges="172 169"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="2644" type="veh_passenger_4.96x2.00" depart="0.0" departLane="0" departPos="47.15" departSpeed="0.20">
        <route edges="170"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="2804" type="veh_passenger_4.66x1.83" depart="0.0" departLane="0" departPos="70.76" departSpeed="2.96">
        <route edges="170"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="2811" type="veh_passenger_5.03x2.04" depart="0.0" departLane="0" departPos="39.63" departSpeed="0.04">
        <route edges="170"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="3146" type="ped_ignoring_0.76x0.74" depart="0.0" departLane="0" departPos="0.00" departSpeed="0.00">
        <route edges="171"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="3343" type="veh_passenger_5.09x1.97" depart="0.0" departLane="0" departPos="20.35" departSpeed="9.92">
        <route edges="173"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="3577" type="veh_passenger_4.64x1.94" depart="0.0" departLane="0" departPos="39.87" departSpeed="13.41">
        <route edges="175"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="4076" type="veh_passenger_4.70x1.90" depart="0.0" departLane="0" departPos="54.60" departSpeed="0.72">
        <route edges="170"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="4124" type="ped_ignoring_0.80x0.58" depart="0.0" departLane="0" departPos="75.58" departSpeed="0.00">
        <route edges="170"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="4169" type="ped_ignoring_0.65x0.55" depart="0.0" departLane="0" departPos="75.58" departSpeed="0.00">
        <route edges="170"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="4763" type="veh_passenger_4.47x2.05" depart="0.0" departLane="0" departPos="62.24" departSpeed="1.68">
        <route edges="170"/>
        <param key="womd_track_index" value="20"/>
    </vehicle>
    <vehicle id="1694" type="veh_passenger_4.59x1.92" depart="0.5" departLane="0" departPos="4.70" departSpeed="13.41">
        <route edges="168 171"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="4721" type="veh_passenger_4.44x1.81" depart="1.8" departLane="0" departPos="4.54" departSpeed="9.57">
        <route edges="172 169"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="1827" type="ped_ignoring_0.63x0.73" depart="2.0" departLane="0" departPos="1.59" departSpeed="0.00">
        <route edges="171"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="2110" type="veh_passenger_4.27x1.86" depart="3.9" departLane="0" departPos="4.37" departSpeed="13.41">
        <route edges="168 171"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="2949" type="veh_passenger_4.98x1.87" depart="4.7" departLane="0" departPos="5.08" departSpeed="13.12">
        <route edges="170"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="2387" type="veh_passenger_5.37x1.86" depart="6.6" departLane="0" departPos="5.47" departSpeed="13.41">
        <route edges="172"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="747" type="veh_passenger_5.12x1.80" depart="7.9" departLane="0" departPos="5.22" departSpeed="12.51">
        <route edges="172"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
</routes>
