<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.79x0.75" vClass="bicycle" length="1.79" width="0.75" minGap="0.5" guiShape="bicycle"/>
    <vType id="veh_passenger_4.14x1.86" vClass="passenger" length="4.14" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.61x1.82" vClass="passenger" length="4.61" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.65x1.86" vClass="passenger" length="4.65" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.88x1.91" vClass="passenger" length="4.88" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.93x2.05" vClass="passenger" length="4.93" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.95x1.92" vClass="passenger" length="4.95" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.96x1.81" vClass="passenger" length="4.96" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.00x2.10" vClass="passenger" length="5.00" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.13x2.14" vClass="passenger" length="5.13" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.22x1.87" vClass="passenger" length="5.22" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.23x1.86" vClass="passenger" length="5.23" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.27x1.99" vClass="passenger" length="5.27" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.27x2.15" vClass="passenger" length="5.27" width="2.15" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.31x2.06" vClass="passenger" length="5.31" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.27x2.55" vClass="passenger" length="6.27" width="2.55" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.57x2.45" vClass="passenger" length="6.57" width="2.45" minGap="0.5" guiShape="passenger"/>
    <vehicle id="227" type="veh_passenger_5.23x1.86" depart="0.0" departLane="0" departPos="72.83" departSpeed="9.86">
        <route edges="298 303"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="804" type="veh_passenger_4.96x1.81" depart="0.0" departLane="0" departPos="61.78" departSpeed="10.95">
        <route edges="303"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="936" type="veh_passenger_5.31x2.06" depart="0.0" departLane="0" departPos="46.80" departSpeed="5.16">
        <route edges="299"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="1845" type="veh_passenger_5.00x2.10" depart="0.0" departLane="0" departPos="54.94" departSpeed="0.00">
        <route edges="300"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="2467" type="veh_passenger_4.61x1.82" depart="0.0" departLane="0" departPos="69.51" departSpeed="0.00">
        <route edges="300"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="2876" type="cyc_bicycle_1.79x0.75" depart="0.0" departLane="0" departPos="69.00" departSpeed="5.07">
        <route edges="299"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="2898" type="veh_passenger_5.13x2.14" depart="0.0" departLane="0" departPos="8.36" departSpeed="9.97">
        <route edges="299"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="3073" type="veh_passenger_4.65x1.86" depart="0.0" departLane="0" departPos="76.66" departSpeed="0.00">
        <route edges="300 299"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="3263" type="veh_passenger_4.88x1.91" depart="0.0" departLane="0" departPos="73.06" departSpeed="0.00">
        <route edges="296 301"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="3604" type="veh_passenger_5.27x2.15" depart="0.0" departLane="0" departPos="47.06" departSpeed="9.89">
        <route edges="302 299"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="3815" type="veh_passenger_4.93x2.05" depart="0.0" departLane="0" departPos="59.53" departSpeed="5.11">
        <route edges="299"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="4155" type="veh_passenger_6.57x2.45" depart="0.0" departLane="0" departPos="46.98" departSpeed="0.50">
        <route edges="300"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="4571" type="veh_passenger_5.27x1.99" depart="0.0" departLane="0" departPos="33.23" departSpeed="5.40">
        <route edges="299"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="4622" type="veh_passenger_5.22x1.87" depart="0.0" departLane="0" departPos="38.62" departSpeed="13.41">
        <route edges="301"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="4726" type="veh_passenger_4.95x1.92" depart="0.0" departLane="0" departPos="62.40" departSpeed="0.00">
        <route edges="300"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="534" type="veh_passenger_4.14x1.86" depart="4.3" departLane="0" departPos="4.24" departSpeed="11.18">
        <route edges="298"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="1816" type="veh_passenger_6.27x2.55" depart="5.8" departLane="0" departPos="6.37" departSpeed="12.75">
        <route edges="296"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
</routes>
