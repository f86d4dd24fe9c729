<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="veh_passenger_4.14x1.86" vClass="passenger" length="4.14" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.33x1.92" vClass="passenger" length="4.33" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.37x1.85" vClass="passenger" length="4.37" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.43x2.05" vClass="passenger" length="4.43" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.45x2.02" vClass="passenger" length="4.45" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.51x1.92" vClass="passenger" length="4.51" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.53x2.03" vClass="passenger" length="4.53" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.68x2.09" vClass="passenger" length="4.68" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.83x2.09" vClass="passenger" length="4.83" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.88x1.91" vClass="passenger" length="4.88" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.00x2.10" vClass="passenger" length="5.00" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.13x2.00" vClass="passenger" length="5.13" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.15x2.12" vClass="passenger" length="5.15" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.25x2.13" vClass="passenger" length="5.25" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.27x1.99" vClass="passenger" length="5.27" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.27x2.15" vClass="passenger" length="5.27" width="2.15" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.31x1.88" vClass="passenger" length="5.31" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.31x2.06" vClass="passenger" length="5.31" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.32x1.85" vClass="passenger" length="5.32" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.39x1.80" vClass="passenger" length="5.39" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vehicle id="226" type="veh_passenger_5.39x1.80" depart="0.0" departLane="0" departPos="64.69" departSpeed="11.18">
        <route edges="266"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="533" type="veh_passenger_4.45x2.02" depart="0.0" departLane="0" departPos="74.75" departSpeed="0.00">
        <route edges="268 273"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="803" type="veh_passenger_4.14x1.86" depart="0.0" departLane="0" departPos="61.94" departSpeed="0.00">
        <route edges="274"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="935" type="veh_passenger_5.31x2.06" depart="0.0" departLane="0" departPos="69.17" departSpeed="0.00">
        <route edges="274"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="1242" type="veh_passenger_5.31x1.88" depart="0.0" departLane="0" departPos="60.55" departSpeed="0.00">
        <route edges="270 269"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="1842" type="veh_passenger_4.83x2.09" depart="0.0" departLane="0" departPos="68.70" departSpeed="11.16">
        <route edges="264 272"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="2463" type="veh_passenger_5.13x2.00" depart="0.0" departLane="0" departPos="54.80" departSpeed="0.00">
        <route edges="274"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="2785" type="veh_passenger_4.53x2.03" depart="0.0" departLane="0" departPos="52.17" departSpeed="8.40">
        <route edges="270 266"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="2871" type="veh_passenger_4.37x1.85" depart="0.0" departLane="0" departPos="58.11" departSpeed="6.22">
        <route edges="268"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="2894" type="veh_passenger_5.00x2.10" depart="0.0" departLane="0" departPos="43.46" departSpeed="0.00">
        <route edges="271"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="3068" type="veh_passenger_5.27x1.99" depart="0.0" departLane="0" departPos="57.92" departSpeed="0.00">
        <route edges="271"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="3809" type="veh_passenger_4.33x1.92" depart="0.0" departLane="0" departPos="50.62" departSpeed="0.00">
        <route edges="271"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="4348" type="veh_passenger_5.27x2.15" depart="0.0" departLane="0" departPos="28.43" departSpeed="0.00">
        <route edges="271"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="4369" type="veh_passenger_4.43x2.05" depart="0.0" departLane="0" departPos="68.70" departSpeed="0.55">
        <route edges="265 273"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="4532" type="veh_passenger_4.88x1.91" depart="0.0" departLane="0" departPos="36.01" departSpeed="0.00">
        <route edges="271"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="3257" type="veh_passenger_5.25x2.13" depart="0.8" departLane="0" departPos="5.35" departSpeed="11.18">
        <route edges="270 266"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="4035" type="veh_passenger_5.15x2.12" depart="2.9" departLane="0" departPos="5.25" departSpeed="9.90">
        <route edges="270 266"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="4148" type="veh_passenger_4.68x2.09" depart="4.5" departLane="0" departPos="4.78" departSpeed="11.15">
        <route edges="264"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="2417" type="veh_passenger_5.32x1.85" depart="6.1" departLane="0" departPos="5.42" departSpeed="10.30">
        <route edges="270"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="1214" type="veh_passenger_4.51x1.92" depart="6.5" departLane="0" departPos="4.61" departSpeed="11.52">
        <route edges="274"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
</routes>
