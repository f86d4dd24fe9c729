<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="ped_ignoring_0.63x0.73" vClass="ignoring" length="0.63" width="0.73" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.65x0.55" vClass="ignoring" length="0.65" width="0.55" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.76x0.74" vClass="ignoring" length="0.76" width="0.74" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="ped_ignoring_0.80x0.58" vClass="ignoring" length="0.80" width="0.58" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="veh_passenger_4.27x1.86" vClass="passenger" length="4.27" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.44x1.81" vClass="passenger" length="4.44" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.59x1.92" vClass="passenger" length="4.59" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.70x1.90" vClass="passenger" length="4.70" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.87x2.03" vClass="passenger" length="4.87" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.93x2.10" vClass="passenger" length="4.93" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.96x2.00" vClass="passenger" length="4.96" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.98x1.87" vClass="passenger" length="4.98" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.03x2.04" vClass="passenger" length="5.03" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.12x1.80" vClass="passenger" length="5.12" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.13x2.08" vClass="passenger" length="5.13" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.37x1.86" vClass="passenger" length="5.37" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.38x2.02" vClass="passenger" length="5.38" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vehicle id="1211" type="veh_passenger_4.87x2.03" depart="0.0" departLane="0" departPos="33.36" departSpeed="13.41">
        <route edges="175"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="1903" type="ped_ignoring_0.80x0.58" depart="0.0" departLane="0" departPos="75.58" departSpeed="0.00">
        <route edges="170"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="2077" type="veh_passenger_4.70x1.90" depart="0.0" departLane="0" departPos="16.24" departSpeed="12.60">
        <route edges="175"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="2393" type="ped_ignoring_0.65x0.55" depart="0.0" departLane="0" departPos="75.58" departSpeed="0.00">
        <route edges="170"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="2647" type="veh_passenger_4.96x2.00" depart="0.0" departLane="0" departPos="75.58" departSpeed="5.59">
        <route edges="170 175"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="3154" type="veh_passenger_4.98x1.87" depart="0.0" departLane="0" departPos="60.82" departSpeed="3.68">
        <route edges="170"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="4134" type="veh_passenger_5.38x2.02" depart="0.0" departLane="0" departPos="56.85" departSpeed="8.47">
        <route edges="174 171"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="4775" type="ped_ignoring_0.76x0.74" depart="0.0" departLane="0" departPos="0.00" departSpeed="0.00">
        <route edges="171"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="4790" type="veh_passenger_5.03x2.04" depart="0.0" departLane="0" departPos="71.82" departSpeed="4.32">
        <route edges="170"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="911" type="veh_passenger_5.13x2.08" depart="0.4" departLane="0" departPos="5.23" departSpeed="13.37">
        <route edges="172 169"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="4013" type="veh_passenger_4.59x1.92" depart="1.0" departLane="0" departPos="4.70" departSpeed="13.41">
        <route edges="168 171"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="923" type="veh_passenger_4.44x1.81" depart="2.3" departLane="0" departPos="4.54" departSpeed="9.57">
        <route edges="172 169"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="2116" type="ped_ignoring_0.63x0.73" depart="2.5" departLane="0" departPos="1.59" departSpeed="0.00">
        <route edges="171"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="2112" type="veh_passenger_4.27x1.86" depart="4.4" departLane="0" departPos="4.37" departSpeed="13.41">
        <route edges="168 171"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="4087" type="veh_passenger_4.93x2.10" depart="6.8" departLane="0" departPos="5.03" departSpeed="12.74">
        <route edges="170"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="2650" type="veh_passenger_5.37x1.86" depart="7.1" departLane="0" departPos="5.47" departSpeed="13.41">
        <route edges="172"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="1096" type="veh_passenger_5.12x1.80" depart="8.4" departLane="0" departPos="5.22" departSpeed="12.51">
        <route edges="172"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
</routes>
