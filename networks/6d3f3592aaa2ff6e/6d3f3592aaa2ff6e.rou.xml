<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.74x0.74" vClass="bicycle" length="1.74" width="0.74" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.86x0.69" vClass="bicycle" length="1.86" width="0.69" minGap="0.5" guiShape="bicycle"/>
    <vType id="ped_ignoring_0.88x0.73" vClass="ignoring" length="0.88" width="0.73" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="veh_passenger_4.25x2.04" vClass="passenger" length="4.25" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.27x1.87" vClass="passenger" length="4.27" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.34x2.08" vClass="passenger" length="4.34" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.36x1.97" vClass="passenger" length="4.36" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.43x1.83" vClass="passenger" length="4.43" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.52x2.04" vClass="passenger" length="4.52" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.67x1.80" vClass="passenger" length="4.67" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.70x2.08" vClass="passenger" length="4.70" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.77x1.82" vClass="passenger" length="4.77" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.03x2.06" vClass="passenger" length="5.03" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.07x1.83" vClass="passenger" length="5.07" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.11x1.81" vClass="passenger" length="5.11" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.14x1.94" vClass="passenger" length="5.14" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.15x1.93" vClass="passenger" length="5.15" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.18x1.85" vClass="passenger" length="5.18" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.22x1.98" vClass="passenger" length="5.22" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.22x2.08" vClass="passenger" length="5.22" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.26x2.14" vClass="passenger" length="5.26" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.38x1.92" vClass="passenger" length="5.38" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.63x2.28" vClass="passenger" length="7.63" width="2.28" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.29x2.36" vClass="passenger" length="8.29" width="2.36" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.81x2.42" vClass="passenger" length="8.81" width="2.42" minGap="0.5" guiShape="passenger"/>
    <vehicle id="71" type="veh_passenger_4.70x2.08" depart="0.0" departLane="0" departPos="61.27" departSpeed="13.41">
        <route edges="81"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="359" type="veh_passenger_5.38x1.92" depart="0.0" departLane="0" departPos="65.28" departSpeed="0.74">
        <route edges="82"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="450" type="veh_passenger_4.77x1.82" depart="0.0" departLane="0" departPos="73.57" departSpeed="0.00">
        <route edges="82"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="957" type="veh_passenger_8.29x2.36" depart="0.0" departLane="0" departPos="67.89" departSpeed="0.00">
        <route edges="78 86"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="1497" type="cyc_bicycle_1.74x0.74" depart="0.0" departLane="0" departPos="23.52" departSpeed="5.42">
        <route edges="85 81"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="1733" type="veh_passenger_4.67x1.80" depart="0.0" departLane="0" departPos="50.10" departSpeed="11.18">
        <route edges="83"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="2025" type="veh_passenger_5.03x2.06" depart="0.0" departLane="0" departPos="37.59" departSpeed="13.41">
        <route edges="81"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="2654" type="veh_passenger_4.25x2.04" depart="0.0" departLane="0" departPos="48.23" departSpeed="10.45">
        <route edges="84 83"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="3103" type="veh_passenger_4.36x1.97" depart="0.0" departLane="0" departPos="65.64" departSpeed="12.44">
        <route edges="79 87"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="3475" type="veh_passenger_5.22x1.98" depart="0.0" departLane="0" departPos="22.76" departSpeed="13.29">
        <route edges="86"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="3857" type="ped_ignoring_0.88x0.73" depart="0.0" departLane="0" departPos="75.95" departSpeed="0.00">
        <route edges="82"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="4130" type="veh_passenger_4.43x1.83" depart="0.0" departLane="0" departPos="65.90" departSpeed="11.68">
        <route edges="85 81"/>
        <param key="womd_track_index" value="21"/>
    </vehicle>
    <vehicle id="4265" type="veh_passenger_4.27x1.87" depart="0.0" departLane="0" departPos="25.52" departSpeed="11.99">
        <route edges="84 80"/>
        <param key="womd_track_index" value="22"/>
    </vehicle>
    <vehicle id="4389" type="veh_passenger_4.52x2.04" depart="0.0" departLane="0" departPos="39.64" departSpeed="6.10">
        <route edges="78"/>
        <param key="womd_track_index" value="23"/>
    </vehicle>
    <vehicle id="4432" type="veh_passenger_5.26x2.14" depart="0.0" departLane="0" departPos="56.85" departSpeed="0.27">
        <route edges="78"/>
        <param key="womd_track_index" value="24"/>
    </vehicle>
    <vehicle id="1094" type="veh_passenger_5.15x1.93" depart="0.6" departLane="0" departPos="5.26" departSpeed="13.41">
        <route edges="84 80"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="2173" type="veh_passenger_5.22x2.08" depart="0.6" departLane="0" departPos="5.32" departSpeed="13.34">
        <route edges="78"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="3087" type="veh_passenger_5.14x1.94" depart="2.7" departLane="0" departPos="5.24" departSpeed="13.28">
        <route edges="84 80"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="1785" type="veh_passenger_5.07x1.83" depart="3.4" departLane="0" departPos="5.17" departSpeed="9.60">
        <route edges="82"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="2903" type="veh_passenger_5.11x1.81" depart="4.1" departLane="0" departPos="5.20" departSpeed="11.24">
        <route edges="78"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="4037" type="veh_passenger_5.18x1.85" depart="5.1" departLane="0" departPos="5.28" departSpeed="13.41">
        <route edges="79"/>
        <param key="womd_track_index" value="20"/>
    </vehicle>
    <vehicle id="3041" type="veh_passenger_7.63x2.28" depart="5.7" departLane="0" departPos="7.73" departSpeed="12.40">
        <route edges="85"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="3473" type="veh_passenger_8.81x2.42" depart="6.2" departLane="0" departPos="8.91" departSpeed="13.41">
        <route edges="84"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="3083" type="veh_passenger_4.34x2.08" depart="7.4" departLane="0" departPos="4.43" departSpeed="12.71">
        <route edges="85"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="994" type="cyc_bicycle_1.86x0.69" depart="8.1" departLane="0" departPos="1.95" departSpeed="6.24">
        <route edges="79"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
</routes>
