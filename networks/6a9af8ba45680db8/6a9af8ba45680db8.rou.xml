<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.62x0.66" vClass="bicycle" length="1.62" width="0.66" minGap="0.5" guiShape="bicycle"/>
    <vType id="ped_ignoring_0.74x0.86" vClass="ignoring" length="0.74" width="0.86" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="veh_passenger_4.10x2.06" vClass="passenger" length="4.10" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.13x1.93" vClass="passenger" length="4.13" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.25x2.01" vClass="passenger" length="4.25" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.27x2.06" vClass="passenger" length="4.27" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.36x2.06" vClass="passenger" length="4.36" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.45x1.91" vClass="passenger" length="4.45" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.61x1.94" vClass="passenger" length="4.61" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.71x1.94" vClass="passenger" length="4.71" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.88x2.03" vClass="passenger" length="4.88" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.13x2.11" vClass="passenger" length="5.13" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.31x1.90" vClass="passenger" length="5.31" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.52x2.45" vClass="passenger" length="8.52" width="2.45" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.89x2.52" vClass="passenger" length="8.89" width="2.52" minGap="0.5" guiShape="passenger"/>
    <vehicle id="16" type="veh_passenger_4.25x2.01" depart="0.0" departLane="0" departPos="40.22" departSpeed="13.12">
        <route edges="90"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="470" type="veh_passenger_4.13x1.93" depart="0.0" departLane="0" departPos="64.82" departSpeed="0.00">
        <route edges="83 90"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="1217" type="veh_passenger_4.71x1.94" depart="0.0" departLane="0" departPos="56.54" departSpeed="1.27">
        <route edges="87"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="1600" type="veh_passenger_4.27x2.06" depart="0.0" departLane="0" departPos="71.41" departSpeed="1.29">
        <route edges="87"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="1830" type="veh_passenger_4.61x1.94" depart="0.0" departLane="0" departPos="19.58" departSpeed="12.75">
        <route edges="86"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="1930" type="veh_passenger_4.88x2.03" depart="0.0" departLane="0" departPos="62.67" departSpeed="1.67">
        <route edges="87"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="2289" type="veh_passenger_5.13x2.11" depart="0.0" departLane="0" departPos="7.92" departSpeed="13.41">
        <route edges="83"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="3330" type="cyc_bicycle_1.62x0.66" depart="0.0" departLane="0" departPos="73.67" departSpeed="2.95">
        <route edges="87 84"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="3745" type="veh_passenger_4.45x1.91" depart="0.0" departLane="0" departPos="28.10" departSpeed="12.39">
        <route edges="85 88"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="4137" type="veh_passenger_4.10x2.06" depart="0.0" departLane="0" departPos="17.68" departSpeed="13.41">
        <route edges="89 86"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="4553" type="veh_passenger_4.36x2.06" depart="0.0" departLane="0" departPos="46.80" departSpeed="0.00">
        <route edges="83"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="4711" type="veh_passenger_8.89x2.52" depart="0.0" departLane="0" departPos="58.19" departSpeed="0.00">
        <route edges="83"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="2487" type="ped_ignoring_0.74x0.86" depart="1.1" departLane="0" departPos="10.58" departSpeed="0.00">
        <route edges="88"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="1896" type="veh_passenger_5.31x1.90" depart="1.7" departLane="0" departPos="5.41" departSpeed="12.93">
        <route edges="89 86"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="3731" type="veh_passenger_8.52x2.45" depart="6.7" departLane="0" departPos="8.62" departSpeed="13.41">
        <route edges="89"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
</routes>
