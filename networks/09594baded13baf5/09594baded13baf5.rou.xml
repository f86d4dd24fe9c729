<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.66x0.88" vClass="bicycle" length="1.66" width="0.88" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.67x0.84" vClass="bicycle" length="1.67" width="0.84" minGap="0.5" guiShape="bicycle"/>
    <vType id="ped_ignoring_0.65x0.76" vClass="ignoring" length="0.65" width="0.76" minGap="0.5" guiShape="pedestrian" maxSpeed="3.0"/>
    <vType id="veh_passenger_4.12x1.97" vClass="passenger" length="4.12" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.13x1.85" vClass="passenger" length="4.13" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.21x1.97" vClass="passenger" length="4.21" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.26x2.00" vClass="passenger" length="4.26" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.51x2.14" vClass="passenger" length="4.51" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.56x2.10" vClass="passenger" length="4.56" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.66x2.15" vClass="passenger" length="4.66" width="2.15" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.70x1.81" vClass="passenger" length="4.70" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.73x2.01" vClass="passenger" length="4.73" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.80x1.98" vClass="passenger" length="4.80" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.81x1.90" vClass="passenger" length="4.81" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.89x1.97" vClass="passenger" length="4.89" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.90x1.81" vClass="passenger" length="4.90" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.97x1.95" vClass="passenger" length="4.97" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.99x1.99" vClass="passenger" length="4.99" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.01x1.95" vClass="passenger" length="5.01" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.24x2.13" vClass="passenger" length="5.24" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.29x2.06" vClass="passenger" length="5.29" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.37x2.14" vClass="passenger" length="5.37" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.39x1.93" vClass="passenger" length="5.39" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vehicle id="236" type="veh_passenger_4.99x1.99" depart="0.0" departLane="0" departPos="59.58" departSpeed="0.00">
        <route edges="292"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="433" type="veh_passenger_5.01x1.95" depart="0.0" departLane="0" departPos="73.91" departSpeed="0.00">
        <route edges="294 293"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="1099" type="veh_passenger_4.73x2.01" depart="0.0" departLane="0" departPos="10.83" departSpeed="11.64">
        <route edges="296"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="1136" type="veh_passenger_5.24x2.13" depart="0.0" departLane="0" departPos="66.36" departSpeed="11.18">
        <route edges="293"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="1787" type="ped_ignoring_0.65x0.76" depart="0.0" departLane="0" departPos="0.00" departSpeed="0.00">
        <route edges="293"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="1910" type="veh_passenger_4.90x1.81" depart="0.0" departLane="0" departPos="74.05" departSpeed="0.00">
        <route edges="289 297"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="2330" type="cyc_bicycle_1.67x0.84" depart="0.0" departLane="0" departPos="15.11" departSpeed="4.94">
        <route edges="295"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="2563" type="veh_passenger_4.56x2.10" depart="0.0" departLane="0" departPos="17.60" departSpeed="13.41">
        <route edges="289"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="2600" type="veh_passenger_4.66x2.15" depart="0.0" departLane="0" departPos="52.24" departSpeed="0.01">
        <route edges="292"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="2784" type="veh_passenger_5.37x2.14" depart="0.0" departLane="0" departPos="46.94" departSpeed="13.41">
        <route edges="291"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="3232" type="veh_passenger_4.21x1.97" depart="0.0" departLane="0" departPos="74.05" departSpeed="12.60">
        <route edges="288 296"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="3459" type="veh_passenger_4.51x2.14" depart="0.0" departLane="0" departPos="74.22" departSpeed="0.00">
        <route edges="292"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="3684" type="veh_passenger_4.89x1.97" depart="0.0" departLane="0" departPos="67.02" departSpeed="0.00">
        <route edges="292"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="3857" type="veh_passenger_4.70x1.81" depart="0.0" departLane="0" departPos="66.62" departSpeed="0.03">
        <route edges="289"/>
        <param key="womd_track_index" value="20"/>
    </vehicle>
    <vehicle id="4951" type="veh_passenger_4.80x1.98" depart="0.0" departLane="0" departPos="61.83" departSpeed="10.26">
        <route edges="294 290"/>
        <param key="womd_track_index" value="22"/>
    </vehicle>
    <vehicle id="880" type="veh_passenger_4.26x2.00" depart="0.1" departLane="0" departPos="4.36" departSpeed="11.11">
        <route edges="292"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="3721" type="veh_passenger_4.12x1.97" depart="1.9" departLane="0" departPos="4.22" departSpeed="13.41">
        <route edges="288 296"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="3069" type="veh_passenger_4.81x1.90" depart="2.9" departLane="0" departPos="4.90" departSpeed="13.41">
        <route edges="294 293"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="1430" type="veh_passenger_5.29x2.06" depart="5.0" departLane="0" departPos="5.39" departSpeed="13.41">
        <route edges="288"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="3517" type="veh_passenger_5.39x1.93" depart="5.9" departLane="0" departPos="5.49" departSpeed="13.12">
        <route edges="295"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="4282" type="veh_passenger_4.13x1.85" depart="6.6" departLane="0" departPos="4.23" departSpeed="13.41">
        <route edges="289"/>
        <param key="womd_track_index" value="21"/>
    </vehicle>
    <vehicle id="131" type="veh_passenger_4.97x1.95" depart="7.4" departLane="0" departPos="5.06" departSpeed="12.96">
        <route edges="294"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="377" type="cyc_bicycle_1.66x0.88" depart="8.0" departLane="0" departPos="1.76" departSpeed="6.04">
        <route edges="292"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
</routes>
