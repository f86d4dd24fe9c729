<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.63x0.79" vClass="bicycle" length="1.63" width="0.79" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.65x0.87" vClass="bicycle" length="1.65" width="0.87" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.82x0.85" vClass="bicycle" length="1.82" width="0.85" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.83x0.66" vClass="bicycle" length="1.83" width="0.66" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.84x0.70" vClass="bicycle" length="1.84" width="0.70" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.84x0.74" vClass="bicycle" length="1.84" width="0.74" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.84x0.86" vClass="bicycle" length="1.84" width="0.86" minGap="0.5" guiShape="bicycle"/>
    <vType id="veh_passenger_4.11x1.99" vClass="passenger" length="4.11" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.14x1.83" vClass="passenger" length="4.14" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.14x1.86" vClass="passenger" length="4.14" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.16x1.80" vClass="passenger" length="4.16" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.19x1.81" vClass="passenger" length="4.19" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.19x2.01" vClass="passenger" length="4.19" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.20x1.80" vClass="passenger" length="4.20" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.21x2.00" vClass="passenger" length="4.21" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.22x1.82" vClass="passenger" length="4.22" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.23x2.07" vClass="passenger" length="4.23" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.23x2.09" vClass="passenger" length="4.23" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.24x1.82" vClass="passenger" length="4.24" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.27x2.04" vClass="passenger" length="4.27" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.29x1.87" vClass="passenger" length="4.29" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.30x1.92" vClass="passenger" length="4.30" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.33x1.99" vClass="passenger" length="4.33" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.35x2.04" vClass="passenger" length="4.35" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.35x2.14" vClass="passenger" length="4.35" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.36x1.85" vClass="passenger" length="4.36" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.37x2.05" vClass="passenger" length="4.37" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.38x1.82" vClass="passenger" length="4.38" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.39x1.88" vClass="passenger" length="4.39" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.40x1.87" vClass="passenger" length="4.40" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.40x2.09" vClass="passenger" length="4.40" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.41x2.01" vClass="passenger" length="4.41" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.42x1.82" vClass="passenger" length="4.42" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.43x1.89" vClass="passenger" length="4.43" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.45x2.03" vClass="passenger" length="4.45" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.45x2.05" vClass="passenger" length="4.45" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.48x1.96" vClass="passenger" length="4.48" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.49x1.81" vClass="passenger" length="4.49" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.50x1.93" vClass="passenger" length="4.50" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.51x1.93" vClass="passenger" length="4.51" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.51x2.01" vClass="passenger" length="4.51" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.54x1.94" vClass="passenger" length="4.54" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.54x2.13" vClass="passenger" length="4.54" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.55x2.08" vClass="passenger" length="4.55" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.58x1.86" vClass="passenger" length="4.58" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.58x2.12" vClass="passenger" length="4.58" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.58x2.13" vClass="passenger" length="4.58" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.60x2.12" vClass="passenger" length="4.60" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.61x1.87" vClass="passenger" length="4.61" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.65x1.99" vClass="passenger" length="4.65" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.67x1.93" vClass="passenger" length="4.67" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.68x2.09" vClass="passenger" length="4.68" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.69x1.89" vClass="passenger" length="4.69" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.69x2.02" vClass="passenger" length="4.69" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.69x2.12" vClass="passenger" length="4.69" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.70x2.15" vClass="passenger" length="4.70" width="2.15" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.73x2.15" vClass="passenger" length="4.73" width="2.15" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.75x2.03" vClass="passenger" length="4.75" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.78x1.84" vClass="passenger" length="4.78" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.79x1.96" vClass="passenger" length="4.79" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.81x1.95" vClass="passenger" length="4.81" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.82x1.98" vClass="passenger" length="4.82" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.82x2.11" vClass="passenger" length="4.82" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.86x1.86" vClass="passenger" length="4.86" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.86x2.11" vClass="passenger" length="4.86" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.87x1.82" vClass="passenger" length="4.87" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.88x1.91" vClass="passenger" length="4.88" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.89x1.93" vClass="passenger" length="4.89" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.91x2.09" vClass="passenger" length="4.91" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.93x1.94" vClass="passenger" length="4.93" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.95x2.02" vClass="passenger" length="4.95" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.96x1.87" vClass="passenger" length="4.96" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.97x2.11" vClass="passenger" length="4.97" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.99x2.04" vClass="passenger" length="4.99" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.00x1.82" vClass="passenger" length="5.00" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.00x2.04" vClass="passenger" length="5.00" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.04x1.98" vClass="passenger" length="5.04" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.04x2.08" vClass="passenger" length="5.04" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.06x2.14" vClass="passenger" length="5.06" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.07x1.85" vClass="passenger" length="5.07" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.07x2.08" vClass="passenger" length="5.07" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.18x2.08" vClass="passenger" length="5.18" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.19x2.08" vClass="passenger" length="5.19" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.21x1.88" vClass="passenger" length="5.21" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.21x2.15" vClass="passenger" length="5.21" width="2.15" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.23x2.08" vClass="passenger" length="5.23" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.23x2.14" vClass="passenger" length="5.23" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.24x1.81" vClass="passenger" length="5.24" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.25x1.96" vClass="passenger" length="5.25" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.26x1.83" vClass="passenger" length="5.26" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.27x1.93" vClass="passenger" length="5.27" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.27x2.06" vClass="passenger" length="5.27" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.29x1.90" vClass="passenger" length="5.29" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.29x2.00" vClass="passenger" length="5.29" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.29x2.03" vClass="passenger" length="5.29" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.29x2.08" vClass="passenger" length="5.29" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.29x2.10" vClass="passenger" length="5.29" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.32x2.05" vClass="passenger" length="5.32" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.33x1.95" vClass="passenger" length="5.33" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.39x1.96" vClass="passenger" length="5.39" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.39x1.99" vClass="passenger" length="5.39" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.39x2.02" vClass="passenger" length="5.39" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.39x2.07" vClass="passenger" length="5.39" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.40x2.14" vClass="passenger" length="5.40" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.21x2.26" vClass="passenger" length="6.21" width="2.26" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.62x2.26" vClass="passenger" length="6.62" width="2.26" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.74x2.30" vClass="passenger" length="6.74" width="2.30" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.11x2.28" vClass="passenger" length="7.11" width="2.28" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.57x2.31" vClass="passenger" length="7.57" width="2.31" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.81x2.39" vClass="passenger" length="7.81" width="2.39" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.89x2.44" vClass="passenger" length="7.89" width="2.44" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.51x2.26" vClass="passenger" length="8.51" width="2.26" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.65x2.24" vClass="passenger" length="8.65" width="2.24" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_9.45x2.49" vClass="passenger" length="9.45" width="2.49" minGap="0.5" guiShape="passenger"/>
    <vehicle id="15" type="cyc_bicycle_1.84x0.74" depart="0.0" departLane="0" departPos="64.72" departSpeed="0.00">
        <route edges="234"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="99" type="veh_passenger_4.22x1.82" depart="0.0" departLane="0" departPos="43.94" departSpeed="0.00">
        <route edges="190"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="124" type="veh_passenger_4.51x2.01" depart="0.0" departLane="0" departPos="44.89" departSpeed="0.00">
        <route edges="192"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="155" type="veh_passenger_4.58x2.12" depart="0.0" departLane="0" departPos="67.08" departSpeed="0.00">
        <route edges="200"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="184" type="veh_passenger_5.29x2.10" depart="0.0" departLane="0" departPos="47.86" departSpeed="0.00">
        <route edges="200"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="207" type="veh_passenger_7.11x2.28" depart="0.0" departLane="0" departPos="45.16" departSpeed="9.05">
        <route edges="200"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="325" type="veh_passenger_4.48x1.96" depart="0.0" departLane="0" departPos="21.61" departSpeed="0.00">
        <route edges="200"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="347" type="veh_passenger_5.00x1.82" depart="0.0" departLane="0" departPos="7.41" departSpeed="11.94">
        <route edges="201 195"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="449" type="veh_passenger_4.11x1.99" depart="0.0" departLane="0" departPos="18.91" departSpeed="16.37">
        <route edges="197 228 191"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="489" type="cyc_bicycle_1.65x0.87" depart="0.0" departLane="0" departPos="58.55" departSpeed="5.81">
        <route edges="213 200"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="496" type="veh_passenger_4.24x1.82" depart="0.0" departLane="0" departPos="47.45" departSpeed="19.57">
        <route edges="197 228 191"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="527" type="veh_passenger_4.95x2.02" depart="0.0" departLane="0" departPos="33.95" departSpeed="0.00">
        <route edges="200"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="558" type="veh_passenger_4.91x2.09" depart="0.0" departLane="0" departPos="12.65" departSpeed="0.00">
        <route edges="190"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="562" type="veh_passenger_4.16x1.80" depart="0.0" departLane="0" departPos="46.28" departSpeed="11.61">
        <route edges="201 195"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="589" type="veh_passenger_4.99x2.04" depart="0.0" departLane="0" departPos="31.79" departSpeed="11.93">
        <route edges="219 187"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="704" type="veh_passenger_4.36x1.85" depart="0.0" departLane="0" departPos="40.86" departSpeed="0.00">
        <route edges="216"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="734" type="veh_passenger_4.88x1.91" depart="0.0" departLane="0" departPos="29.28" departSpeed="20.12">
        <route edges="210 199"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="794" type="veh_passenger_5.29x1.90" depart="0.0" departLane="0" departPos="52.28" departSpeed="11.69">
        <route edges="219 187"/>
        <param key="womd_track_index" value="20"/>
    </vehicle>
    <vehicle id="807" type="veh_passenger_4.82x2.11" depart="0.0" departLane="0" departPos="37.85" departSpeed="17.28">
        <route edges="198 231"/>
        <param key="womd_track_index" value="21"/>
    </vehicle>
    <vehicle id="880" type="veh_passenger_5.29x2.03" depart="0.0" departLane="0" departPos="26.22" departSpeed="0.10">
        <route edges="216"/>
        <param key="womd_track_index" value="23"/>
    </vehicle>
    <vehicle id="907" type="veh_passenger_5.21x2.15" depart="0.0" departLane="0" departPos="21.17" departSpeed="0.00">
        <route edges="190"/>
        <param key="womd_track_index" value="24"/>
    </vehicle>
    <vehicle id="940" type="veh_passenger_4.35x2.14" depart="0.0" departLane="0" departPos="59.09" departSpeed="0.04">
        <route edges="234"/>
        <param key="womd_track_index" value="25"/>
    </vehicle>
    <vehicle id="948" type="veh_passenger_4.86x2.11" depart="0.0" departLane="0" departPos="38.33" departSpeed="0.00">
        <route edges="190"/>
        <param key="womd_track_index" value="26"/>
    </vehicle>
    <vehicle id="1070" type="veh_passenger_4.69x2.12" depart="0.0" departLane="0" departPos="25.36" departSpeed="0.00">
        <route edges="192"/>
        <param key="womd_track_index" value="28"/>
    </vehicle>
    <vehicle id="1100" type="veh_passenger_5.06x2.14" depart="0.0" departLane="0" departPos="71.92" departSpeed="11.57">
        <route edges="219 187"/>
        <param key="womd_track_index" value="29"/>
    </vehicle>
    <vehicle id="1191" type="veh_passenger_4.54x1.94" depart="0.0" departLane="0" departPos="19.10" departSpeed="0.00">
        <route edges="192"/>
        <param key="womd_track_index" value="30"/>
    </vehicle>
    <vehicle id="1226" type="veh_passenger_4.23x2.09" depart="0.0" departLane="0" departPos="69.32" departSpeed="12.03">
        <route edges="201 195"/>
        <param key="womd_track_index" value="31"/>
    </vehicle>
    <vehicle id="1248" type="veh_passenger_5.21x1.88" depart="0.0" departLane="0" departPos="45.42" departSpeed="7.16">
        <route edges="213 200"/>
        <param key="womd_track_index" value="32"/>
    </vehicle>
    <vehicle id="1296" type="cyc_bicycle_1.84x0.86" depart="0.0" departLane="0" departPos="11.27" departSpeed="5.95">
        <route edges="204"/>
        <param key="womd_track_index" value="33"/>
    </vehicle>
    <vehicle id="1323" type="veh_passenger_4.33x1.99" depart="0.0" departLane="0" departPos="52.82" departSpeed="0.06">
        <route edges="207"/>
        <param key="womd_track_index" value="34"/>
    </vehicle>
    <vehicle id="1398" type="veh_passenger_5.04x1.98" depart="0.0" departLane="0" departPos="64.27" departSpeed="20.12">
        <route edges="228 191"/>
        <param key="womd_track_index" value="35"/>
    </vehicle>
    <vehicle id="1603" type="veh_passenger_5.39x2.07" depart="0.0" departLane="0" departPos="33.28" departSpeed="13.41">
        <route edges="193 219"/>
        <param key="womd_track_index" value="38"/>
    </vehicle>
    <vehicle id="1647" type="veh_passenger_4.86x1.86" depart="0.0" departLane="0" departPos="4.95" departSpeed="11.63">
        <route edges="188"/>
        <param key="womd_track_index" value="39"/>
    </vehicle>
    <vehicle id="1652" type="veh_passenger_4.87x1.82" depart="0.0" departLane="0" departPos="48.10" departSpeed="9.01">
        <route edges="186 204"/>
        <param key="womd_track_index" value="40"/>
    </vehicle>
    <vehicle id="1745" type="veh_passenger_4.60x2.12" depart="0.0" departLane="0" departPos="18.96" departSpeed="11.18">
        <route edges="225"/>
        <param key="womd_track_index" value="41"/>
    </vehicle>
    <vehicle id="1907" type="veh_passenger_4.45x2.05" depart="0.0" departLane="0" departPos="59.50" departSpeed="20.12">
        <route edges="199"/>
        <param key="womd_track_index" value="43"/>
    </vehicle>
    <vehicle id="1909" type="veh_passenger_4.82x1.98" depart="0.0" departLane="0" departPos="33.24" departSpeed="12.40">
        <route edges="187"/>
        <param key="womd_track_index" value="44"/>
    </vehicle>
    <vehicle id="1958" type="veh_passenger_4.93x1.94" depart="0.0" departLane="0" departPos="14.23" departSpeed="13.11">
        <route edges="185 201"/>
        <param key="womd_track_index" value="46"/>
    </vehicle>
    <vehicle id="2031" type="veh_passenger_4.58x1.86" depart="0.0" departLane="0" departPos="27.62" departSpeed="0.00">
        <route edges="200"/>
        <param key="womd_track_index" value="49"/>
    </vehicle>
    <vehicle id="2069" type="veh_passenger_4.68x2.09" depart="0.0" departLane="0" departPos="59.87" departSpeed="0.00">
        <route edges="207"/>
        <param key="womd_track_index" value="50"/>
    </vehicle>
    <vehicle id="2113" type="veh_passenger_4.73x2.15" depart="0.0" departLane="0" departPos="25.91" departSpeed="19.63">
        <route edges="191"/>
        <param key="womd_track_index" value="51"/>
    </vehicle>
    <vehicle id="2135" type="veh_passenger_5.27x2.06" depart="0.0" departLane="0" departPos="32.15" departSpeed="0.00">
        <route edges="192"/>
        <param key="womd_track_index" value="52"/>
    </vehicle>
    <vehicle id="2157" type="veh_passenger_4.65x1.99" depart="0.0" departLane="0" departPos="47.87" departSpeed="0.00">
        <route edges="216"/>
        <param key="womd_track_index" value="53"/>
    </vehicle>
    <vehicle id="2192" type="veh_passenger_4.41x2.01" depart="0.0" departLane="0" departPos="20.85" departSpeed="10.58">
        <route edges="213"/>
        <param key="womd_track_index" value="55"/>
    </vehicle>
    <vehicle id="2267" type="veh_passenger_4.75x2.03" depart="0.0" departLane="0" departPos="42.68" departSpeed="12.73">
        <route edges="222 188"/>
        <param key="womd_track_index" value="57"/>
    </vehicle>
    <vehicle id="2576" type="cyc_bicycle_1.82x0.85" depart="0.0" departLane="0" departPos="43.77" departSpeed="7.25">
        <route edges="188"/>
        <param key="womd_track_index" value="58"/>
    </vehicle>
    <vehicle id="2711" type="veh_passenger_4.69x1.89" depart="0.0" departLane="0" departPos="15.59" departSpeed="0.00">
        <route edges="190"/>
        <param key="womd_track_index" value="60"/>
    </vehicle>
    <vehicle id="2720" type="veh_passenger_7.57x2.31" depart="0.0" departLane="0" departPos="14.33" departSpeed="0.00">
        <route edges="200"/>
        <param key="womd_track_index" value="61"/>
    </vehicle>
    <vehicle id="2771" type="veh_passenger_4.51x1.93" depart="0.0" departLane="0" departPos="53.21" departSpeed="13.31">
        <route edges="187"/>
        <param key="womd_track_index" value="63"/>
    </vehicle>
    <vehicle id="2921" type="veh_passenger_4.58x2.13" depart="0.0" departLane="0" departPos="58.14" departSpeed="19.48">
        <route edges="191"/>
        <param key="womd_track_index" value="64"/>
    </vehicle>
    <vehicle id="2962" type="veh_passenger_4.43x1.89" depart="0.0" departLane="0" departPos="58.22" departSpeed="14.04">
        <route edges="190 213"/>
        <param key="womd_track_index" value="65"/>
    </vehicle>
    <vehicle id="2970" type="veh_passenger_4.40x2.09" depart="0.0" departLane="0" departPos="50.99" departSpeed="0.00">
        <route edges="192"/>
        <param key="womd_track_index" value="66"/>
    </vehicle>
    <vehicle id="2990" type="veh_passenger_4.49x1.81" depart="0.0" departLane="0" departPos="32.58" departSpeed="0.00">
        <route edges="190"/>
        <param key="womd_track_index" value="67"/>
    </vehicle>
    <vehicle id="3036" type="cyc_bicycle_1.84x0.70" depart="0.0" departLane="0" departPos="20.15" departSpeed="5.50">
        <route edges="231"/>
        <param key="womd_track_index" value="68"/>
    </vehicle>
    <vehicle id="3054" type="veh_passenger_4.67x1.93" depart="0.0" departLane="0" departPos="10.63" departSpeed="12.40">
        <route edges="219 187"/>
        <param key="womd_track_index" value="69"/>
    </vehicle>
    <vehicle id="3098" type="veh_passenger_4.79x1.96" depart="0.0" departLane="0" departPos="26.82" departSpeed="11.93">
        <route edges="201 195"/>
        <param key="womd_track_index" value="70"/>
    </vehicle>
    <vehicle id="3194" type="veh_passenger_5.24x1.81" depart="0.0" departLane="0" departPos="45.06" departSpeed="0.51">
        <route edges="207"/>
        <param key="womd_track_index" value="71"/>
    </vehicle>
    <vehicle id="3205" type="veh_passenger_4.78x1.84" depart="0.0" departLane="0" departPos="41.19" departSpeed="0.00">
        <route edges="190"/>
        <param key="womd_track_index" value="72"/>
    </vehicle>
    <vehicle id="3302" type="veh_passenger_5.07x2.08" depart="0.0" departLane="0" departPos="53.01" departSpeed="0.00">
        <route edges="190"/>
        <param key="womd_track_index" value="74"/>
    </vehicle>
    <vehicle id="3304" type="veh_passenger_4.21x2.00" depart="0.0" departLane="0" departPos="38.68" departSpeed="0.00">
        <route edges="192"/>
        <param key="womd_track_index" value="75"/>
    </vehicle>
    <vehicle id="3384" type="cyc_bicycle_1.83x0.66" depart="0.0" departLane="0" departPos="21.87" departSpeed="5.12">
        <route edges="194"/>
        <param key="womd_track_index" value="76"/>
    </vehicle>
    <vehicle id="3397" type="veh_passenger_4.37x2.05" depart="0.0" departLane="0" departPos="35.36" departSpeed="0.00">
        <route edges="190"/>
        <param key="womd_track_index" value="77"/>
    </vehicle>
    <vehicle id="3431" type="veh_passenger_7.81x2.39" depart="0.0" departLane="0" departPos="54.29" departSpeed="12.51">
        <route edges="185 201 195"/>
        <param key="womd_track_index" value="78"/>
    </vehicle>
    <vehicle id="3443" type="veh_passenger_5.26x1.83" depart="0.0" departLane="0" departPos="40.63" departSpeed="0.00">
        <route edges="200"/>
        <param key="womd_track_index" value="79"/>
    </vehicle>
    <vehicle id="3498" type="veh_passenger_5.27x1.93" depart="0.0" departLane="0" departPos="18.32" departSpeed="0.00">
        <route edges="190"/>
        <param key="womd_track_index" value="80"/>
    </vehicle>
    <vehicle id="3546" type="veh_passenger_5.39x1.96" depart="0.0" departLane="0" departPos="54.30" departSpeed="11.42">
        <route edges="196"/>
        <param key="womd_track_index" value="81"/>
    </vehicle>
    <vehicle id="3576" type="veh_passenger_6.62x2.26" depart="0.0" departLane="0" departPos="9.64" departSpeed="0.00">
        <route edges="190"/>
        <param key="womd_track_index" value="82"/>
    </vehicle>
    <vehicle id="3613" type="veh_passenger_4.97x2.11" depart="0.0" departLane="0" departPos="60.25" departSpeed="10.15">
        <route edges="200"/>
        <param key="womd_track_index" value="84"/>
    </vehicle>
    <vehicle id="3629" type="veh_passenger_9.45x2.49" depart="0.0" departLane="0" departPos="47.04" departSpeed="0.00">
        <route edges="190"/>
        <param key="womd_track_index" value="85"/>
    </vehicle>
    <vehicle id="3723" type="veh_passenger_4.14x1.83" depart="0.0" departLane="0" departPos="50.13" departSpeed="0.00">
        <route edges="190"/>
        <param key="womd_track_index" value="86"/>
    </vehicle>
    <vehicle id="4192" type="veh_passenger_4.35x2.04" depart="0.0" departLane="0" departPos="57.25" departSpeed="0.00">
        <route edges="192"/>
        <param key="womd_track_index" value="93"/>
    </vehicle>
    <vehicle id="4264" type="veh_passenger_4.55x2.08" depart="0.0" departLane="0" departPos="26.72" departSpeed="0.00">
        <route edges="190"/>
        <param key="womd_track_index" value="94"/>
    </vehicle>
    <vehicle id="4274" type="veh_passenger_4.42x1.82" depart="0.0" departLane="0" departPos="32.12" departSpeed="7.25">
        <route edges="188"/>
        <param key="womd_track_index" value="95"/>
    </vehicle>
    <vehicle id="4339" type="veh_passenger_8.65x2.24" depart="0.0" departLane="0" departPos="57.02" departSpeed="0.00">
        <route edges="216"/>
        <param key="womd_track_index" value="97"/>
    </vehicle>
    <vehicle id="4368" type="veh_passenger_4.69x2.02" depart="0.0" departLane="0" departPos="28.82" departSpeed="16.14">
        <route edges="190 216"/>
        <param key="womd_track_index" value="99"/>
    </vehicle>
    <vehicle id="4387" type="veh_passenger_5.25x1.96" depart="0.0" departLane="0" departPos="65.22" departSpeed="12.66">
        <route edges="193 219 187"/>
        <param key="womd_track_index" value="101"/>
    </vehicle>
    <vehicle id="4395" type="veh_passenger_4.96x1.87" depart="0.0" departLane="0" departPos="55.76" departSpeed="0.00">
        <route edges="190"/>
        <param key="womd_track_index" value="102"/>
    </vehicle>
    <vehicle id="4435" type="veh_passenger_5.00x2.04" depart="0.0" departLane="0" departPos="51.35" departSpeed="10.97">
        <route edges="194 222"/>
        <param key="womd_track_index" value="103"/>
    </vehicle>
    <vehicle id="4465" type="veh_passenger_4.70x2.15" depart="0.0" departLane="0" departPos="33.82" departSpeed="0.00">
        <route edges="216"/>
        <param key="womd_track_index" value="104"/>
    </vehicle>
    <vehicle id="4480" type="veh_passenger_4.93x1.94" depart="0.0" departLane="0" departPos="72.37" departSpeed="12.06">
        <route edges="194 222 188"/>
        <param key="womd_track_index" value="105"/>
    </vehicle>
    <vehicle id="4612" type="veh_passenger_5.39x1.99" depart="0.0" departLane="0" departPos="10.94" departSpeed="18.78">
        <route edges="228 191"/>
        <param key="womd_track_index" value="106"/>
    </vehicle>
    <vehicle id="4641" type="veh_passenger_4.40x1.87" depart="0.0" departLane="0" departPos="42.92" departSpeed="11.74">
        <route edges="195"/>
        <param key="womd_track_index" value="107"/>
    </vehicle>
    <vehicle id="4644" type="cyc_bicycle_1.63x0.79" depart="0.0" departLane="0" departPos="45.63" departSpeed="5.39">
        <route edges="225"/>
        <param key="womd_track_index" value="108"/>
    </vehicle>
    <vehicle id="4651" type="veh_passenger_4.20x1.80" depart="0.0" departLane="0" departPos="67.71" departSpeed="6.67">
        <route edges="186 204"/>
        <param key="womd_track_index" value="109"/>
    </vehicle>
    <vehicle id="4768" type="veh_passenger_5.04x2.08" depart="0.0" departLane="0" departPos="24.01" departSpeed="11.73">
        <route edges="195"/>
        <param key="womd_track_index" value="111"/>
    </vehicle>
    <vehicle id="4799" type="veh_passenger_4.54x2.13" depart="0.0" departLane="0" departPos="4.92" departSpeed="11.49">
        <route edges="187"/>
        <param key="womd_track_index" value="112"/>
    </vehicle>
    <vehicle id="4905" type="veh_passenger_4.89x1.93" depart="0.0" departLane="0" departPos="70.07" departSpeed="12.37">
        <route edges="222 188"/>
        <param key="womd_track_index" value="113"/>
    </vehicle>
    <vehicle id="4967" type="veh_passenger_5.23x2.14" depart="0.0" departLane="0" departPos="4.47" departSpeed="11.80">
        <route edges="195"/>
        <param key="womd_track_index" value="114"/>
    </vehicle>
    <vehicle id="4973" type="veh_passenger_4.19x1.81" depart="0.0" departLane="0" departPos="20.34" departSpeed="12.54">
        <route edges="186 204"/>
        <param key="womd_track_index" value="115"/>
    </vehicle>
    <vehicle id="1913" type="veh_passenger_5.29x2.08" depart="0.3" departLane="0" departPos="5.38" departSpeed="20.12">
        <route edges="189 210 199"/>
        <param key="womd_track_index" value="45"/>
    </vehicle>
    <vehicle id="399" type="veh_passenger_4.27x2.04" depart="0.5" departLane="0" departPos="4.37" departSpeed="13.41">
        <route edges="193 219"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="4685" type="veh_passenger_5.33x1.95" depart="0.5" departLane="0" departPos="5.43" departSpeed="12.43">
        <route edges="186 204"/>
        <param key="womd_track_index" value="110"/>
    </vehicle>
    <vehicle id="4019" type="veh_passenger_4.45x2.03" depart="1.0" departLane="0" departPos="4.56" departSpeed="13.41">
        <route edges="185 201"/>
        <param key="womd_track_index" value="88"/>
    </vehicle>
    <vehicle id="4125" type="veh_passenger_4.81x1.95" depart="1.7" departLane="0" departPos="4.90" departSpeed="18.84">
        <route edges="189 210"/>
        <param key="womd_track_index" value="91"/>
    </vehicle>
    <vehicle id="4283" type="veh_passenger_4.30x1.92" depart="1.8" departLane="0" departPos="4.40" departSpeed="20.12">
        <route edges="197 228"/>
        <param key="womd_track_index" value="96"/>
    </vehicle>
    <vehicle id="3749" type="veh_passenger_5.18x2.08" depart="2.2" departLane="0" departPos="5.28" departSpeed="11.15">
        <route edges="185 201"/>
        <param key="womd_track_index" value="87"/>
    </vehicle>
    <vehicle id="712" type="veh_passenger_4.39x1.88" depart="2.4" departLane="0" departPos="4.49" departSpeed="20.12">
        <route edges="198 234"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="2013" type="veh_passenger_5.39x2.02" depart="2.4" departLane="0" departPos="5.48" departSpeed="13.41">
        <route edges="193 219"/>
        <param key="womd_track_index" value="48"/>
    </vehicle>
    <vehicle id="4079" type="veh_passenger_4.23x2.07" depart="2.6" departLane="0" departPos="4.33" departSpeed="12.41">
        <route edges="194"/>
        <param key="womd_track_index" value="89"/>
    </vehicle>
    <vehicle id="4092" type="veh_passenger_4.14x1.86" depart="2.9" departLane="0" departPos="4.24" departSpeed="12.80">
        <route edges="186"/>
        <param key="womd_track_index" value="90"/>
    </vehicle>
    <vehicle id="2650" type="veh_passenger_5.23x2.08" depart="3.4" departLane="0" departPos="5.33" departSpeed="20.12">
        <route edges="198 231"/>
        <param key="womd_track_index" value="59"/>
    </vehicle>
    <vehicle id="4384" type="veh_passenger_5.29x2.00" depart="3.5" departLane="0" departPos="5.39" departSpeed="18.41">
        <route edges="197 228"/>
        <param key="womd_track_index" value="100"/>
    </vehicle>
    <vehicle id="1777" type="veh_passenger_7.89x2.44" depart="4.0" departLane="0" departPos="7.99" departSpeed="12.48">
        <route edges="193"/>
        <param key="womd_track_index" value="42"/>
    </vehicle>
    <vehicle id="2000" type="veh_passenger_5.19x2.08" depart="4.3" departLane="0" departPos="5.29" departSpeed="9.89">
        <route edges="194"/>
        <param key="womd_track_index" value="47"/>
    </vehicle>
    <vehicle id="3215" type="veh_passenger_4.19x2.01" depart="5.0" departLane="0" departPos="4.30" departSpeed="13.41">
        <route edges="185"/>
        <param key="womd_track_index" value="73"/>
    </vehicle>
    <vehicle id="1423" type="veh_passenger_8.51x2.26" depart="5.2" departLane="0" departPos="8.60" departSpeed="19.89">
        <route edges="189 210"/>
        <param key="womd_track_index" value="36"/>
    </vehicle>
    <vehicle id="4350" type="veh_passenger_6.74x2.30" depart="6.2" departLane="0" departPos="6.84" departSpeed="19.28">
        <route edges="198"/>
        <param key="womd_track_index" value="98"/>
    </vehicle>
    <vehicle id="2200" type="veh_passenger_4.29x1.87" depart="6.6" departLane="0" departPos="4.39" departSpeed="13.41">
        <route edges="185"/>
        <param key="womd_track_index" value="56"/>
    </vehicle>
    <vehicle id="436" type="veh_passenger_5.32x2.05" depart="6.7" departLane="0" departPos="5.42" departSpeed="13.41">
        <route edges="186"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="2734" type="veh_passenger_5.07x1.85" depart="6.7" departLane="0" departPos="5.17" departSpeed="19.94">
        <route edges="189"/>
        <param key="womd_track_index" value="62"/>
    </vehicle>
    <vehicle id="1573" type="veh_passenger_6.21x2.26" depart="7.4" departLane="0" departPos="6.31" departSpeed="20.12">
        <route edges="190"/>
        <param key="womd_track_index" value="37"/>
    </vehicle>
    <vehicle id="3581" type="veh_passenger_4.14x1.86" depart="7.5" departLane="0" departPos="52.49" departSpeed="8.56">
        <route edges="186"/>
        <param key="womd_track_index" value="83"/>
    </vehicle>
    <vehicle id="1056" type="veh_passenger_4.38x1.82" depart="7.7" departLane="0" departPos="4.48" departSpeed="19.46">
        <route edges="198"/>
        <param key="womd_track_index" value="27"/>
    </vehicle>
    <vehicle id="2172" type="veh_passenger_4.50x1.93" depart="7.7" departLane="0" departPos="4.60" departSpeed="12.29">
        <route edges="186"/>
        <param key="womd_track_index" value="54"/>
    </vehicle>
    <vehicle id="815" type="veh_passenger_4.61x1.87" depart="8.2" departLane="0" departPos="4.71" departSpeed="13.33">
        <route edges="185"/>
        <param key="womd_track_index" value="22"/>
    </vehicle>
    <vehicle id="4144" type="veh_passenger_5.40x2.14" depart="8.9" departLane="0" departPos="5.49" departSpeed="20.12">
        <route edges="189"/>
        <param key="womd_track_index" value="92"/>
    </vehicle>
</routes>
