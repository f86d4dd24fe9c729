<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.73x0.62" vClass="bicycle" length="1.73" width="0.62" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.81x0.86" vClass="bicycle" length="1.81" width="0.86" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.81x0.89" vClass="bicycle" length="1.81" width="0.89" minGap="0.5" guiShape="bicycle"/>
    <vType id="veh_passenger_4.12x2.05" vClass="passenger" length="4.12" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.20x1.88" vClass="passenger" length="4.20" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.57x2.07" vClass="passenger" length="4.57" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.11x2.06" vClass="passenger" length="5.11" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.12x1.85" vClass="passenger" length="5.12" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.27x1.80" vClass="passenger" length="5.27" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.25x2.29" vClass="passenger" length="7.25" width="2.29" minGap="0.5" guiShape="passenger"/>
    <vehicle id="157" type="veh_passenger_4.57x2.07" depart="0.0" departLane="0" departPos="56.13" departSpeed="3.22">
        <route edges="173"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="477" type="cyc_bicycle_1.81x0.89" depart="0.0" departLane="0" departPos="71.94" departSpeed="1.74">
        <route edges="173 170"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="742" type="veh_passenger_7.25x2.29" depart="0.0" departLane="0" departPos="61.84" departSpeed="8.79">
        <route edges="171 170"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="1157" type="veh_passenger_5.27x1.80" depart="0.0" departLane="0" departPos="68.11" departSpeed="0.85">
        <route edges="169 174"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="1359" type="veh_passenger_4.12x2.05" depart="0.0" departLane="0" departPos="70.64" departSpeed="2.68">
        <route edges="167 174"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="1564" type="veh_passenger_5.11x2.06" depart="0.0" departLane="0" departPos="55.44" departSpeed="5.84">
        <route edges="167"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="3666" type="veh_passenger_4.20x1.88" depart="0.0" departLane="0" departPos="60.38" departSpeed="9.53">
        <route edges="174"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="3970" type="cyc_bicycle_1.73x0.62" depart="0.0" departLane="0" departPos="74.83" departSpeed="1.98">
        <route edges="167 170"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="4245" type="veh_passenger_5.12x1.85" depart="0.0" departLane="0" departPos="67.60" departSpeed="1.62">
        <route edges="173 170"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="1574" type="cyc_bicycle_1.81x0.86" depart="5.8" departLane="0" departPos="1.91" departSpeed="5.36">
        <route edges="171"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
</routes>
