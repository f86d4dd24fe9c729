<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.65x0.63" vClass="bicycle" length="1.65" width="0.63" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.69x0.90" vClass="bicycle" length="1.69" width="0.90" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.80x0.81" vClass="bicycle" length="1.80" width="0.81" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.81x0.80" vClass="bicycle" length="1.81" width="0.80" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.81x0.81" vClass="bicycle" length="1.81" width="0.81" minGap="0.5" guiShape="bicycle"/>
    <vType id="veh_passenger_4.11x1.81" vClass="passenger" length="4.11" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.11x1.99" vClass="passenger" length="4.11" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.11x2.12" vClass="passenger" length="4.11" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.12x2.10" vClass="passenger" length="4.12" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.13x1.85" vClass="passenger" length="4.13" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.13x1.96" vClass="passenger" length="4.13" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.13x1.97" vClass="passenger" length="4.13" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.14x1.83" vClass="passenger" length="4.14" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.18x1.96" vClass="passenger" length="4.18" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.20x1.94" vClass="passenger" length="4.20" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.20x2.05" vClass="passenger" length="4.20" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.21x2.00" vClass="passenger" length="4.21" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.22x1.82" vClass="passenger" length="4.22" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.22x1.84" vClass="passenger" length="4.22" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.23x1.95" vClass="passenger" length="4.23" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.23x2.13" vClass="passenger" length="4.23" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.24x1.82" vClass="passenger" length="4.24" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.27x1.94" vClass="passenger" length="4.27" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.29x1.96" vClass="passenger" length="4.29" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.29x2.04" vClass="passenger" length="4.29" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.29x2.09" vClass="passenger" length="4.29" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.31x2.05" vClass="passenger" length="4.31" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.35x2.04" vClass="passenger" length="4.35" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.37x2.05" vClass="passenger" length="4.37" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.40x2.09" vClass="passenger" length="4.40" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.42x1.98" vClass="passenger" length="4.42" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.42x1.99" vClass="passenger" length="4.42" width="1.99" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.42x2.10" vClass="passenger" length="4.42" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.45x2.03" vClass="passenger" length="4.45" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.45x2.04" vClass="passenger" length="4.45" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.48x1.82" vClass="passenger" length="4.48" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.48x1.87" vClass="passenger" length="4.48" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.48x1.96" vClass="passenger" length="4.48" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.49x1.81" vClass="passenger" length="4.49" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.49x1.93" vClass="passenger" length="4.49" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.51x1.93" vClass="passenger" length="4.51" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.51x2.01" vClass="passenger" length="4.51" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.52x2.06" vClass="passenger" length="4.52" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.53x1.80" vClass="passenger" length="4.53" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.53x1.92" vClass="passenger" length="4.53" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.53x2.10" vClass="passenger" length="4.53" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.54x1.93" vClass="passenger" length="4.54" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.54x1.94" vClass="passenger" length="4.54" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.54x2.15" vClass="passenger" length="4.54" width="2.15" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.55x2.08" vClass="passenger" length="4.55" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.56x1.86" vClass="passenger" length="4.56" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.57x2.07" vClass="passenger" length="4.57" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.58x1.86" vClass="passenger" length="4.58" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.58x2.12" vClass="passenger" length="4.58" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.59x1.94" vClass="passenger" length="4.59" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.59x2.06" vClass="passenger" length="4.59" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.59x2.11" vClass="passenger" length="4.59" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.60x1.90" vClass="passenger" length="4.60" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.60x1.93" vClass="passenger" length="4.60" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.61x1.87" vClass="passenger" length="4.61" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.61x1.93" vClass="passenger" length="4.61" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.61x1.98" vClass="passenger" length="4.61" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.63x1.88" vClass="passenger" length="4.63" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.65x1.90" vClass="passenger" length="4.65" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.68x2.02" vClass="passenger" length="4.68" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.69x1.89" vClass="passenger" length="4.69" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.69x2.02" vClass="passenger" length="4.69" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.69x2.12" vClass="passenger" length="4.69" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.70x1.93" vClass="passenger" length="4.70" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.75x1.90" vClass="passenger" length="4.75" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.76x1.85" vClass="passenger" length="4.76" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.76x2.11" vClass="passenger" length="4.76" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.78x1.84" vClass="passenger" length="4.78" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.80x1.86" vClass="passenger" length="4.80" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.80x1.94" vClass="passenger" length="4.80" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.80x2.02" vClass="passenger" length="4.80" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.80x2.11" vClass="passenger" length="4.80" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.81x2.14" vClass="passenger" length="4.81" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.82x1.83" vClass="passenger" length="4.82" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.82x2.02" vClass="passenger" length="4.82" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.85x2.01" vClass="passenger" length="4.85" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.86x2.11" vClass="passenger" length="4.86" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.89x2.05" vClass="passenger" length="4.89" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.90x1.94" vClass="passenger" length="4.90" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.91x1.90" vClass="passenger" length="4.91" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.91x2.09" vClass="passenger" length="4.91" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.92x2.02" vClass="passenger" length="4.92" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.92x2.05" vClass="passenger" length="4.92" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.93x1.94" vClass="passenger" length="4.93" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.94x1.83" vClass="passenger" length="4.94" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.94x2.09" vClass="passenger" length="4.94" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.95x2.02" vClass="passenger" length="4.95" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.96x1.87" vClass="passenger" length="4.96" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.98x2.07" vClass="passenger" length="4.98" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.99x1.95" vClass="passenger" length="4.99" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.99x2.08" vClass="passenger" length="4.99" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.02x1.80" vClass="passenger" length="5.02" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.02x1.94" vClass="passenger" length="5.02" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.04x1.98" vClass="passenger" length="5.04" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.05x1.92" vClass="passenger" length="5.05" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.05x2.00" vClass="passenger" length="5.05" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.07x2.08" vClass="passenger" length="5.07" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.07x2.10" vClass="passenger" length="5.07" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.08x1.94" vClass="passenger" length="5.08" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.10x1.91" vClass="passenger" length="5.10" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.14x1.85" vClass="passenger" length="5.14" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.14x2.14" vClass="passenger" length="5.14" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.15x2.05" vClass="passenger" length="5.15" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.18x1.91" vClass="passenger" length="5.18" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.18x2.00" vClass="passenger" length="5.18" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.18x2.08" vClass="passenger" length="5.18" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.19x2.14" vClass="passenger" length="5.19" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.20x1.94" vClass="passenger" length="5.20" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.21x2.12" vClass="passenger" length="5.21" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.21x2.15" vClass="passenger" length="5.21" width="2.15" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.22x2.11" vClass="passenger" length="5.22" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.24x2.07" vClass="passenger" length="5.24" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.24x2.14" vClass="passenger" length="5.24" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.25x1.85" vClass="passenger" length="5.25" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.25x1.96" vClass="passenger" length="5.25" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.26x1.83" vClass="passenger" length="5.26" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.27x1.93" vClass="passenger" length="5.27" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.27x1.94" vClass="passenger" length="5.27" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.27x2.06" vClass="passenger" length="5.27" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.29x1.92" vClass="passenger" length="5.29" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.29x2.00" vClass="passenger" length="5.29" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.29x2.08" vClass="passenger" length="5.29" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.29x2.10" vClass="passenger" length="5.29" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.30x1.84" vClass="passenger" length="5.30" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.33x2.01" vClass="passenger" length="5.33" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.33x2.12" vClass="passenger" length="5.33" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.34x2.12" vClass="passenger" length="5.34" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.34x2.15" vClass="passenger" length="5.34" width="2.15" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.35x1.89" vClass="passenger" length="5.35" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.36x2.10" vClass="passenger" length="5.36" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.37x1.90" vClass="passenger" length="5.37" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.37x1.91" vClass="passenger" length="5.37" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.38x1.89" vClass="passenger" length="5.38" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.40x2.13" vClass="passenger" length="5.40" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.54x2.49" vClass="passenger" length="6.54" width="2.49" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.62x2.26" vClass="passenger" length="6.62" width="2.26" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.74x2.28" vClass="passenger" length="6.74" width="2.28" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.12x2.22" vClass="passenger" length="7.12" width="2.22" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.12x2.36" vClass="passenger" length="7.12" width="2.36" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.28x2.55" vClass="passenger" length="7.28" width="2.55" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.57x2.31" vClass="passenger" length="7.57" width="2.31" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.72x2.32" vClass="passenger" length="7.72" width="2.32" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.89x2.44" vClass="passenger" length="7.89" width="2.44" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.02x2.25" vClass="passenger" length="8.02" width="2.25" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.26x2.42" vClass="passenger" length="8.26" width="2.42" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.88x2.33" vClass="passenger" length="8.88" width="2.33" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_9.22x2.28" vClass="passenger" length="9.22" width="2.28" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_9.35x2.58" vClass="passenger" length="9.35" width="2.58" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_9.45x2.49" vClass="passenger" length="9.45" width="2.49" minGap="0.5" guiShape="passenger"/>
    <vehicle id="14" type="veh_passenger_4.13x1.96" depart="0.0" departLane="0" departPos="18.79" departSpeed="5.69">
        <route edges="208"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="49" type="veh_passenger_4.42x1.98" depart="0.0" departLane="0" departPos="26.81" departSpeed="13.41">
        <route edges="198 230"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="61" type="veh_passenger_4.11x1.99" depart="0.0" departLane="0" departPos="3.44" departSpeed="7.97">
        <route edges="190"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="106" type="veh_passenger_4.93x1.94" depart="0.0" departLane="0" departPos="52.30" departSpeed="10.38">
        <route edges="224 202"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="152" type="veh_passenger_4.37x2.05" depart="0.0" departLane="0" departPos="35.36" departSpeed="0.00">
        <route edges="193"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="164" type="veh_passenger_4.99x2.08" depart="0.0" departLane="0" departPos="77.50" departSpeed="10.99">
        <route edges="212 201"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="180" type="veh_passenger_5.08x1.94" depart="0.0" departLane="0" departPos="15.43" departSpeed="6.28">
        <route edges="233 208"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="318" type="cyc_bicycle_1.65x0.63" depart="0.0" departLane="0" departPos="26.51" departSpeed="5.18">
        <route edges="187 215"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="340" type="veh_passenger_5.34x2.15" depart="0.0" departLane="0" departPos="45.37" departSpeed="18.08">
        <route edges="236 194"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="386" type="veh_passenger_4.92x2.05" depart="0.0" departLane="0" departPos="33.78" departSpeed="8.85">
        <route edges="190"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="390" type="veh_passenger_4.31x2.05" depart="0.0" departLane="0" departPos="76.91" departSpeed="16.27">
        <route edges="236 194"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="427" type="cyc_bicycle_1.81x0.80" depart="0.0" departLane="0" departPos="28.87" departSpeed="5.67">
        <route edges="208"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="439" type="veh_passenger_4.69x1.89" depart="0.0" departLane="0" departPos="15.59" departSpeed="0.00">
        <route edges="193"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="479" type="veh_passenger_4.18x1.96" depart="0.0" departLane="0" departPos="51.80" departSpeed="12.74">
        <route edges="209 200"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="576" type="veh_passenger_4.95x2.02" depart="0.0" departLane="0" departPos="33.95" departSpeed="0.00">
        <route edges="208"/>
        <param key="womd_track_index" value="21"/>
    </vehicle>
    <vehicle id="634" type="veh_passenger_5.24x2.07" depart="0.0" departLane="0" departPos="41.66" departSpeed="12.82">
        <route edges="227 188"/>
        <param key="womd_track_index" value="23"/>
    </vehicle>
    <vehicle id="718" type="veh_passenger_4.76x1.85" depart="0.0" departLane="0" departPos="11.22" departSpeed="12.41">
        <route edges="189"/>
        <param key="womd_track_index" value="27"/>
    </vehicle>
    <vehicle id="791" type="veh_passenger_8.88x2.33" depart="0.0" departLane="0" departPos="67.08" departSpeed="12.04">
        <route edges="186 212 201"/>
        <param key="womd_track_index" value="28"/>
    </vehicle>
    <vehicle id="798" type="veh_passenger_4.80x2.11" depart="0.0" departLane="0" departPos="66.16" departSpeed="11.11">
        <route edges="227 188"/>
        <param key="womd_track_index" value="29"/>
    </vehicle>
    <vehicle id="860" type="veh_passenger_4.45x2.03" depart="0.0" departLane="0" departPos="12.71" departSpeed="11.18">
        <route edges="224 202"/>
        <param key="womd_track_index" value="31"/>
    </vehicle>
    <vehicle id="869" type="veh_passenger_5.26x1.83" depart="0.0" departLane="0" departPos="40.63" departSpeed="0.00">
        <route edges="208"/>
        <param key="womd_track_index" value="32"/>
    </vehicle>
    <vehicle id="921" type="veh_passenger_8.26x2.42" depart="0.0" departLane="0" departPos="54.01" departSpeed="12.35">
        <route edges="185 209"/>
        <param key="womd_track_index" value="34"/>
    </vehicle>
    <vehicle id="928" type="veh_passenger_4.75x1.90" depart="0.0" departLane="0" departPos="4.86" departSpeed="12.07">
        <route edges="199 233"/>
        <param key="womd_track_index" value="35"/>
    </vehicle>
    <vehicle id="1079" type="veh_passenger_6.54x2.49" depart="0.0" departLane="0" departPos="23.25" departSpeed="17.31">
        <route edges="236 194"/>
        <param key="womd_track_index" value="38"/>
    </vehicle>
    <vehicle id="1094" type="veh_passenger_6.74x2.28" depart="0.0" departLane="0" departPos="50.67" departSpeed="9.57">
        <route edges="190"/>
        <param key="womd_track_index" value="39"/>
    </vehicle>
    <vehicle id="1118" type="veh_passenger_4.69x2.12" depart="0.0" departLane="0" departPos="25.36" departSpeed="0.00">
        <route edges="196"/>
        <param key="womd_track_index" value="40"/>
    </vehicle>
    <vehicle id="1201" type="veh_passenger_5.21x2.15" depart="0.0" departLane="0" departPos="21.17" departSpeed="0.00">
        <route edges="193"/>
        <param key="womd_track_index" value="43"/>
    </vehicle>
    <vehicle id="1222" type="veh_passenger_7.89x2.44" depart="0.0" departLane="0" departPos="7.27" departSpeed="11.18">
        <route edges="242 190"/>
        <param key="womd_track_index" value="44"/>
    </vehicle>
    <vehicle id="1391" type="veh_passenger_4.54x2.15" depart="0.0" departLane="0" departPos="18.91" departSpeed="11.72">
        <route edges="212 201"/>
        <param key="womd_track_index" value="47"/>
    </vehicle>
    <vehicle id="1406" type="veh_passenger_5.33x2.12" depart="0.0" departLane="0" departPos="30.24" departSpeed="13.41">
        <route edges="200"/>
        <param key="womd_track_index" value="49"/>
    </vehicle>
    <vehicle id="1481" type="veh_passenger_4.78x1.84" depart="0.0" departLane="0" departPos="41.19" departSpeed="0.00">
        <route edges="193"/>
        <param key="womd_track_index" value="50"/>
    </vehicle>
    <vehicle id="1527" type="veh_passenger_4.54x1.93" depart="0.0" departLane="0" departPos="78.13" departSpeed="20.12">
        <route edges="221 207"/>
        <param key="womd_track_index" value="51"/>
    </vehicle>
    <vehicle id="1580" type="cyc_bicycle_1.69x0.90" depart="0.0" departLane="0" departPos="55.18" departSpeed="5.72">
        <route edges="199 233"/>
        <param key="womd_track_index" value="54"/>
    </vehicle>
    <vehicle id="1617" type="veh_passenger_4.49x1.81" depart="0.0" departLane="0" departPos="32.58" departSpeed="0.00">
        <route edges="193"/>
        <param key="womd_track_index" value="55"/>
    </vehicle>
    <vehicle id="1642" type="veh_passenger_4.61x1.93" depart="0.0" departLane="0" departPos="50.71" departSpeed="12.73">
        <route edges="201"/>
        <param key="womd_track_index" value="56"/>
    </vehicle>
    <vehicle id="1646" type="veh_passenger_4.94x2.09" depart="0.0" departLane="0" departPos="20.97" departSpeed="11.18">
        <route edges="215 196"/>
        <param key="womd_track_index" value="57"/>
    </vehicle>
    <vehicle id="1699" type="veh_passenger_4.80x1.86" depart="0.0" departLane="0" departPos="51.81" departSpeed="13.41">
        <route edges="200"/>
        <param key="womd_track_index" value="58"/>
    </vehicle>
    <vehicle id="1703" type="veh_passenger_5.27x2.06" depart="0.0" departLane="0" departPos="32.15" departSpeed="0.00">
        <route edges="196"/>
        <param key="womd_track_index" value="59"/>
    </vehicle>
    <vehicle id="1709" type="veh_passenger_4.61x1.98" depart="0.0" departLane="0" departPos="34.84" departSpeed="18.62">
        <route edges="206"/>
        <param key="womd_track_index" value="61"/>
    </vehicle>
    <vehicle id="1710" type="veh_passenger_4.24x1.82" depart="0.0" departLane="0" departPos="56.64" departSpeed="5.69">
        <route edges="233 208"/>
        <param key="womd_track_index" value="62"/>
    </vehicle>
    <vehicle id="1729" type="veh_passenger_4.42x2.10" depart="0.0" departLane="0" departPos="58.36" departSpeed="11.21">
        <route edges="212 201"/>
        <param key="womd_track_index" value="63"/>
    </vehicle>
    <vehicle id="1763" type="veh_passenger_4.90x1.94" depart="0.0" departLane="0" departPos="61.99" departSpeed="17.53">
        <route edges="239 195"/>
        <param key="womd_track_index" value="65"/>
    </vehicle>
    <vehicle id="1848" type="veh_passenger_4.91x1.90" depart="0.0" departLane="0" departPos="59.94" departSpeed="12.36">
        <route edges="202"/>
        <param key="womd_track_index" value="68"/>
    </vehicle>
    <vehicle id="1989" type="veh_passenger_4.59x2.11" depart="0.0" departLane="0" departPos="16.74" departSpeed="13.31">
        <route edges="186 212"/>
        <param key="womd_track_index" value="70"/>
    </vehicle>
    <vehicle id="1992" type="veh_passenger_5.05x2.00" depart="0.0" departLane="0" departPos="35.67" departSpeed="13.21">
        <route edges="188"/>
        <param key="womd_track_index" value="71"/>
    </vehicle>
    <vehicle id="2026" type="veh_passenger_5.34x2.12" depart="0.0" departLane="0" departPos="71.29" departSpeed="13.07">
        <route edges="201"/>
        <param key="womd_track_index" value="72"/>
    </vehicle>
    <vehicle id="2045" type="veh_passenger_4.53x1.92" depart="0.0" departLane="0" departPos="58.24" departSpeed="18.04">
        <route edges="218 206"/>
        <param key="womd_track_index" value="73"/>
    </vehicle>
    <vehicle id="2069" type="veh_passenger_4.61x1.87" depart="0.0" departLane="0" departPos="31.76" departSpeed="12.12">
        <route edges="189"/>
        <param key="womd_track_index" value="74"/>
    </vehicle>
    <vehicle id="2126" type="veh_passenger_5.38x1.89" depart="0.0" departLane="0" departPos="42.80" departSpeed="19.61">
        <route edges="191 218 206"/>
        <param key="womd_track_index" value="76"/>
    </vehicle>
    <vehicle id="2133" type="veh_passenger_4.55x2.08" depart="0.0" departLane="0" departPos="26.72" departSpeed="0.00">
        <route edges="193"/>
        <param key="womd_track_index" value="77"/>
    </vehicle>
    <vehicle id="2138" type="veh_passenger_5.37x1.90" depart="0.0" departLane="0" departPos="28.38" departSpeed="20.12">
        <route edges="204 239 195"/>
        <param key="womd_track_index" value="78"/>
    </vehicle>
    <vehicle id="2220" type="veh_passenger_5.25x1.85" depart="0.0" departLane="0" departPos="56.55" departSpeed="20.12">
        <route edges="207"/>
        <param key="womd_track_index" value="81"/>
    </vehicle>
    <vehicle id="2305" type="veh_passenger_5.29x2.00" depart="0.0" departLane="0" departPos="30.05" departSpeed="5.90">
        <route edges="233 208"/>
        <param key="womd_track_index" value="82"/>
    </vehicle>
    <vehicle id="2460" type="veh_passenger_5.37x1.91" depart="0.0" departLane="0" departPos="52.23" departSpeed="13.41">
        <route edges="198 230 189"/>
        <param key="womd_track_index" value="84"/>
    </vehicle>
    <vehicle id="2485" type="veh_passenger_5.27x1.94" depart="0.0" departLane="0" departPos="69.36" departSpeed="13.41">
        <route edges="197 227 188"/>
        <param key="womd_track_index" value="85"/>
    </vehicle>
    <vehicle id="2497" type="veh_passenger_5.40x2.13" depart="0.0" departLane="0" departPos="9.75" departSpeed="20.12">
        <route edges="205 242"/>
        <param key="womd_track_index" value="86"/>
    </vehicle>
    <vehicle id="2523" type="veh_passenger_4.29x1.96" depart="0.0" departLane="0" departPos="4.71" departSpeed="19.84">
        <route edges="218 206"/>
        <param key="womd_track_index" value="87"/>
    </vehicle>
    <vehicle id="2531" type="veh_passenger_5.07x2.08" depart="0.0" departLane="0" departPos="53.01" departSpeed="0.00">
        <route edges="193"/>
        <param key="womd_track_index" value="88"/>
    </vehicle>
    <vehicle id="2536" type="veh_passenger_5.10x1.91" depart="0.0" departLane="0" departPos="72.49" departSpeed="12.63">
        <route edges="209 200"/>
        <param key="womd_track_index" value="89"/>
    </vehicle>
    <vehicle id="2620" type="veh_passenger_5.02x1.80" depart="0.0" departLane="0" departPos="31.62" departSpeed="12.88">
        <route edges="209 200"/>
        <param key="womd_track_index" value="91"/>
    </vehicle>
    <vehicle id="2654" type="veh_passenger_4.57x2.07" depart="0.0" departLane="0" departPos="61.43" departSpeed="13.64">
        <route edges="194"/>
        <param key="womd_track_index" value="93"/>
    </vehicle>
    <vehicle id="2663" type="veh_passenger_5.20x1.94" depart="0.0" departLane="0" departPos="92.72" departSpeed="12.49">
        <route edges="209 200"/>
        <param key="womd_track_index" value="94"/>
    </vehicle>
    <vehicle id="2729" type="veh_passenger_4.56x1.86" depart="0.0" departLane="0" departPos="61.46" departSpeed="19.62">
        <route edges="204 239 195"/>
        <param key="womd_track_index" value="95"/>
    </vehicle>
    <vehicle id="2763" type="veh_passenger_4.91x2.09" depart="0.0" departLane="0" departPos="12.65" departSpeed="0.00">
        <route edges="193"/>
        <param key="womd_track_index" value="98"/>
    </vehicle>
    <vehicle id="2815" type="veh_passenger_5.18x2.00" depart="0.0" departLane="0" departPos="12.09" departSpeed="15.10">
        <route edges="194"/>
        <param key="womd_track_index" value="100"/>
    </vehicle>
    <vehicle id="2850" type="veh_passenger_5.18x2.08" depart="0.0" departLane="0" departPos="48.49" departSpeed="10.37">
        <route edges="242 190"/>
        <param key="womd_track_index" value="101"/>
    </vehicle>
    <vehicle id="2860" type="veh_passenger_4.81x2.14" depart="0.0" departLane="0" departPos="17.19" departSpeed="12.85">
        <route edges="227 188"/>
        <param key="womd_track_index" value="102"/>
    </vehicle>
    <vehicle id="2967" type="veh_passenger_4.92x2.02" depart="0.0" departLane="0" departPos="35.04" departSpeed="18.38">
        <route edges="203 236 194"/>
        <param key="womd_track_index" value="103"/>
    </vehicle>
    <vehicle id="2973" type="veh_passenger_7.57x2.31" depart="0.0" departLane="0" departPos="14.33" departSpeed="0.00">
        <route edges="208"/>
        <param key="womd_track_index" value="104"/>
    </vehicle>
    <vehicle id="2986" type="veh_passenger_5.27x1.93" depart="0.0" departLane="0" departPos="18.32" departSpeed="0.00">
        <route edges="193"/>
        <param key="womd_track_index" value="105"/>
    </vehicle>
    <vehicle id="3016" type="veh_passenger_4.63x1.88" depart="0.0" departLane="0" departPos="49.80" departSpeed="19.73">
        <route edges="196"/>
        <param key="womd_track_index" value="108"/>
    </vehicle>
    <vehicle id="3017" type="veh_passenger_5.05x1.92" depart="0.0" departLane="0" departPos="62.29" departSpeed="18.39">
        <route edges="206"/>
        <param key="womd_track_index" value="109"/>
    </vehicle>
    <vehicle id="3121" type="veh_passenger_8.02x2.25" depart="0.0" departLane="0" departPos="54.78" departSpeed="11.98">
        <route edges="189"/>
        <param key="womd_track_index" value="111"/>
    </vehicle>
    <vehicle id="3127" type="veh_passenger_4.51x2.01" depart="0.0" departLane="0" departPos="44.89" departSpeed="0.00">
        <route edges="196"/>
        <param key="womd_track_index" value="112"/>
    </vehicle>
    <vehicle id="3138" type="veh_passenger_4.82x2.02" depart="0.0" departLane="0" departPos="23.73" departSpeed="13.41">
        <route edges="202"/>
        <param key="womd_track_index" value="113"/>
    </vehicle>
    <vehicle id="3248" type="veh_passenger_4.65x1.90" depart="0.0" departLane="0" departPos="71.21" departSpeed="12.44">
        <route edges="230 189"/>
        <param key="womd_track_index" value="115"/>
    </vehicle>
    <vehicle id="3249" type="veh_passenger_5.29x2.10" depart="0.0" departLane="0" departPos="47.86" departSpeed="0.00">
        <route edges="208"/>
        <param key="womd_track_index" value="116"/>
    </vehicle>
    <vehicle id="3258" type="veh_passenger_4.29x2.09" depart="0.0" departLane="0" departPos="3.33" departSpeed="10.85">
        <route edges="201"/>
        <param key="womd_track_index" value="117"/>
    </vehicle>
    <vehicle id="3371" type="veh_passenger_6.62x2.26" depart="0.0" departLane="0" departPos="9.64" departSpeed="0.00">
        <route edges="193"/>
        <param key="womd_track_index" value="118"/>
    </vehicle>
    <vehicle id="3501" type="veh_passenger_4.80x1.94" depart="0.0" departLane="0" departPos="14.93" departSpeed="13.41">
        <route edges="185 209"/>
        <param key="womd_track_index" value="119"/>
    </vehicle>
    <vehicle id="3506" type="veh_passenger_9.22x2.28" depart="0.0" departLane="0" departPos="31.89" departSpeed="18.54">
        <route edges="239 195"/>
        <param key="womd_track_index" value="120"/>
    </vehicle>
    <vehicle id="3552" type="veh_passenger_4.22x1.82" depart="0.0" departLane="0" departPos="43.94" departSpeed="0.00">
        <route edges="193"/>
        <param key="womd_track_index" value="123"/>
    </vehicle>
    <vehicle id="3646" type="veh_passenger_4.58x2.12" depart="0.0" departLane="0" departPos="67.08" departSpeed="0.00">
        <route edges="208"/>
        <param key="womd_track_index" value="125"/>
    </vehicle>
    <vehicle id="3671" type="veh_passenger_4.86x2.11" depart="0.0" departLane="0" departPos="38.33" departSpeed="0.00">
        <route edges="193"/>
        <param key="womd_track_index" value="127"/>
    </vehicle>
    <vehicle id="3757" type="veh_passenger_4.52x2.06" depart="0.0" departLane="0" departPos="70.04" departSpeed="13.41">
        <route edges="200"/>
        <param key="womd_track_index" value="129"/>
    </vehicle>
    <vehicle id="3809" type="veh_passenger_4.21x2.00" depart="0.0" departLane="0" departPos="38.68" departSpeed="0.00">
        <route edges="196"/>
        <param key="womd_track_index" value="130"/>
    </vehicle>
    <vehicle id="4006" type="veh_passenger_4.14x1.83" depart="0.0" departLane="0" departPos="50.13" departSpeed="0.00">
        <route edges="193"/>
        <param key="womd_track_index" value="133"/>
    </vehicle>
    <vehicle id="4171" type="veh_passenger_5.15x2.05" depart="0.0" departLane="0" departPos="14.60" departSpeed="13.24">
        <route edges="188"/>
        <param key="womd_track_index" value="135"/>
    </vehicle>
    <vehicle id="4176" type="veh_passenger_9.45x2.49" depart="0.0" departLane="0" departPos="47.04" departSpeed="0.00">
        <route edges="193"/>
        <param key="womd_track_index" value="136"/>
    </vehicle>
    <vehicle id="4177" type="veh_passenger_5.24x2.14" depart="0.0" departLane="0" departPos="35.39" departSpeed="14.97">
        <route edges="194"/>
        <param key="womd_track_index" value="137"/>
    </vehicle>
    <vehicle id="4184" type="veh_passenger_4.54x1.94" depart="0.0" departLane="0" departPos="19.10" departSpeed="0.00">
        <route edges="196"/>
        <param key="womd_track_index" value="138"/>
    </vehicle>
    <vehicle id="4194" type="veh_passenger_4.96x1.87" depart="0.0" departLane="0" departPos="55.76" departSpeed="0.00">
        <route edges="193"/>
        <param key="womd_track_index" value="139"/>
    </vehicle>
    <vehicle id="4198" type="veh_passenger_4.23x2.13" depart="0.0" departLane="0" departPos="64.79" departSpeed="17.28">
        <route edges="203 236 194"/>
        <param key="womd_track_index" value="140"/>
    </vehicle>
    <vehicle id="4341" type="veh_passenger_4.48x1.96" depart="0.0" departLane="0" departPos="21.61" departSpeed="0.00">
        <route edges="208"/>
        <param key="womd_track_index" value="144"/>
    </vehicle>
    <vehicle id="4360" type="veh_passenger_5.04x1.98" depart="0.0" departLane="0" departPos="6.35" departSpeed="5.72">
        <route edges="208"/>
        <param key="womd_track_index" value="145"/>
    </vehicle>
    <vehicle id="4386" type="veh_passenger_4.51x1.93" depart="0.0" departLane="0" departPos="65.77" departSpeed="10.41">
        <route edges="190"/>
        <param key="womd_track_index" value="146"/>
    </vehicle>
    <vehicle id="4446" type="veh_passenger_5.21x2.12" depart="0.0" departLane="0" departPos="38.08" departSpeed="11.72">
        <route edges="212 201"/>
        <param key="womd_track_index" value="147"/>
    </vehicle>
    <vehicle id="4492" type="veh_passenger_4.40x2.09" depart="0.0" departLane="0" departPos="50.99" departSpeed="0.00">
        <route edges="196"/>
        <param key="womd_track_index" value="148"/>
    </vehicle>
    <vehicle id="4515" type="veh_passenger_7.12x2.22" depart="0.0" departLane="0" departPos="60.29" departSpeed="18.91">
        <route edges="195"/>
        <param key="womd_track_index" value="149"/>
    </vehicle>
    <vehicle id="4544" type="veh_passenger_4.42x1.99" depart="0.0" departLane="0" departPos="30.37" departSpeed="13.41">
        <route edges="186 212"/>
        <param key="womd_track_index" value="150"/>
    </vehicle>
    <vehicle id="4574" type="veh_passenger_4.22x1.84" depart="0.0" departLane="0" departPos="45.38" departSpeed="11.04">
        <route edges="215 196"/>
        <param key="womd_track_index" value="151"/>
    </vehicle>
    <vehicle id="4712" type="veh_passenger_4.70x1.93" depart="0.0" departLane="0" departPos="19.79" departSpeed="20.12">
        <route edges="193 224 202"/>
        <param key="womd_track_index" value="153"/>
    </vehicle>
    <vehicle id="4761" type="veh_passenger_4.58x1.86" depart="0.0" departLane="0" departPos="27.62" departSpeed="0.00">
        <route edges="208"/>
        <param key="womd_track_index" value="154"/>
    </vehicle>
    <vehicle id="4797" type="veh_passenger_4.35x2.04" depart="0.0" departLane="0" departPos="57.25" departSpeed="0.00">
        <route edges="196"/>
        <param key="womd_track_index" value="155"/>
    </vehicle>
    <vehicle id="4858" type="veh_passenger_5.25x1.96" depart="0.0" departLane="0" departPos="18.95" departSpeed="8.26">
        <route edges="190"/>
        <param key="womd_track_index" value="158"/>
    </vehicle>
    <vehicle id="4864" type="veh_passenger_5.07x2.10" depart="0.0" departLane="0" departPos="43.43" departSpeed="11.74">
        <route edges="230 189"/>
        <param key="womd_track_index" value="159"/>
    </vehicle>
    <vehicle id="4880" type="veh_passenger_9.35x2.58" depart="0.0" departLane="0" departPos="34.59" departSpeed="9.85">
        <route edges="199 233"/>
        <param key="womd_track_index" value="160"/>
    </vehicle>
    <vehicle id="4886" type="veh_passenger_5.29x2.08" depart="0.0" departLane="0" departPos="44.00" departSpeed="5.79">
        <route edges="233 208"/>
        <param key="womd_track_index" value="161"/>
    </vehicle>
    <vehicle id="4991" type="veh_passenger_5.08x1.94" depart="0.0" departLane="0" departPos="47.87" departSpeed="12.94">
        <route edges="197 227"/>
        <param key="womd_track_index" value="162"/>
    </vehicle>
    <vehicle id="3674" type="veh_passenger_4.45x2.04" depart="0.1" departLane="0" departPos="4.55" departSpeed="10.66">
        <route edges="197 227"/>
        <param key="womd_track_index" value="128"/>
    </vehicle>
    <vehicle id="1393" type="veh_passenger_4.82x1.83" depart="0.3" departLane="0" departPos="4.92" departSpeed="18.86">
        <route edges="191 218 206"/>
        <param key="womd_track_index" value="48"/>
    </vehicle>
    <vehicle id="3033" type="veh_passenger_4.53x1.80" depart="0.5" departLane="0" departPos="4.64" departSpeed="12.38">
        <route edges="198 230"/>
        <param key="womd_track_index" value="110"/>
    </vehicle>
    <vehicle id="4039" type="veh_passenger_4.59x2.06" depart="0.5" departLane="0" departPos="4.69" departSpeed="19.65">
        <route edges="193 224"/>
        <param key="womd_track_index" value="134"/>
    </vehicle>
    <vehicle id="4691" type="veh_passenger_4.29x2.04" depart="0.5" departLane="0" departPos="4.38" departSpeed="20.12">
        <route edges="203 236 194"/>
        <param key="womd_track_index" value="152"/>
    </vehicle>
    <vehicle id="2739" type="veh_passenger_5.30x1.84" depart="0.7" departLane="0" departPos="5.40" departSpeed="13.04">
        <route edges="185 209"/>
        <param key="womd_track_index" value="96"/>
    </vehicle>
    <vehicle id="986" type="veh_passenger_5.36x2.10" depart="0.8" departLane="0" departPos="5.46" departSpeed="20.12">
        <route edges="192 221 207"/>
        <param key="womd_track_index" value="36"/>
    </vehicle>
    <vehicle id="1765" type="veh_passenger_4.60x1.93" depart="1.2" departLane="0" departPos="4.70" departSpeed="19.65">
        <route edges="205 242"/>
        <param key="womd_track_index" value="66"/>
    </vehicle>
    <vehicle id="97" type="veh_passenger_5.14x1.85" depart="1.3" departLane="0" departPos="5.24" departSpeed="13.41">
        <route edges="186 212"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="3233" type="veh_passenger_4.99x1.95" depart="1.4" departLane="0" departPos="5.09" departSpeed="9.74">
        <route edges="199"/>
        <param key="womd_track_index" value="114"/>
    </vehicle>
    <vehicle id="1007" type="cyc_bicycle_1.81x0.81" depart="1.7" departLane="0" departPos="1.92" departSpeed="5.18">
        <route edges="199"/>
        <param key="womd_track_index" value="37"/>
    </vehicle>
    <vehicle id="2988" type="veh_passenger_5.14x2.14" depart="2.3" departLane="0" departPos="5.24" departSpeed="11.96">
        <route edges="197"/>
        <param key="womd_track_index" value="106"/>
    </vehicle>
    <vehicle id="3662" type="veh_passenger_4.11x2.12" depart="2.3" departLane="0" departPos="4.21" departSpeed="20.12">
        <route edges="203 236"/>
        <param key="womd_track_index" value="126"/>
    </vehicle>
    <vehicle id="656" type="veh_passenger_5.33x2.01" depart="2.5" departLane="0" departPos="5.43" departSpeed="11.82">
        <route edges="198 230"/>
        <param key="womd_track_index" value="24"/>
    </vehicle>
    <vehicle id="1759" type="veh_passenger_7.28x2.55" depart="2.6" departLane="0" departPos="7.37" departSpeed="20.12">
        <route edges="191 218"/>
        <param key="womd_track_index" value="64"/>
    </vehicle>
    <vehicle id="682" type="veh_passenger_5.19x2.14" depart="2.7" departLane="0" departPos="5.28" departSpeed="16.70">
        <route edges="203 236"/>
        <param key="womd_track_index" value="25"/>
    </vehicle>
    <vehicle id="2405" type="veh_passenger_4.89x2.05" depart="2.7" departLane="0" departPos="4.99" departSpeed="13.41">
        <route edges="185 209"/>
        <param key="womd_track_index" value="83"/>
    </vehicle>
    <vehicle id="697" type="veh_passenger_4.13x1.85" depart="3.1" departLane="0" departPos="4.23" departSpeed="13.41">
        <route edges="186 212"/>
        <param key="womd_track_index" value="26"/>
    </vehicle>
    <vehicle id="3936" type="veh_passenger_4.20x1.94" depart="3.9" departLane="0" departPos="4.30" departSpeed="20.12">
        <route edges="191 218"/>
        <param key="womd_track_index" value="131"/>
    </vehicle>
    <vehicle id="1971" type="veh_passenger_5.18x1.91" depart="4.2" departLane="0" departPos="5.28" departSpeed="12.97">
        <route edges="186"/>
        <param key="womd_track_index" value="69"/>
    </vehicle>
    <vehicle id="202" type="veh_passenger_4.60x1.90" depart="4.3" departLane="0" departPos="4.70" departSpeed="12.16">
        <route edges="198"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="810" type="veh_passenger_5.14x2.14" depart="4.3" departLane="0" departPos="28.64" departSpeed="11.48">
        <route edges="197 227"/>
        <param key="womd_track_index" value="30"/>
    </vehicle>
    <vehicle id="1704" type="veh_passenger_4.48x1.87" depart="4.3" departLane="0" departPos="4.58" departSpeed="19.64">
        <route edges="205 242"/>
        <param key="womd_track_index" value="60"/>
    </vehicle>
    <vehicle id="4276" type="veh_passenger_7.12x2.36" depart="4.3" departLane="0" departPos="7.22" departSpeed="13.41">
        <route edges="187"/>
        <param key="womd_track_index" value="142"/>
    </vehicle>
    <vehicle id="1200" type="veh_passenger_4.69x2.02" depart="4.5" departLane="0" departPos="4.79" departSpeed="20.12">
        <route edges="204 239"/>
        <param key="womd_track_index" value="42"/>
    </vehicle>
    <vehicle id="1801" type="veh_passenger_5.29x1.92" depart="4.6" departLane="0" departPos="5.39" departSpeed="19.38">
        <route edges="192 221"/>
        <param key="womd_track_index" value="67"/>
    </vehicle>
    <vehicle id="1576" type="veh_passenger_4.49x1.93" depart="4.8" departLane="0" departPos="4.59" departSpeed="13.08">
        <route edges="185"/>
        <param key="womd_track_index" value="53"/>
    </vehicle>
    <vehicle id="3513" type="veh_passenger_4.48x1.82" depart="4.9" departLane="0" departPos="4.58" departSpeed="19.17">
        <route edges="191 218"/>
        <param key="womd_track_index" value="121"/>
    </vehicle>
    <vehicle id="3636" type="veh_passenger_4.23x1.95" depart="5.1" departLane="0" departPos="4.33" departSpeed="19.81">
        <route edges="203 236"/>
        <param key="womd_track_index" value="124"/>
    </vehicle>
    <vehicle id="2621" type="veh_passenger_4.11x1.81" depart="5.3" departLane="0" departPos="4.21" departSpeed="20.12">
        <route edges="193 224"/>
        <param key="womd_track_index" value="92"/>
    </vehicle>
    <vehicle id="255" type="veh_passenger_4.59x2.11" depart="5.4" departLane="0" departPos="16.66" departSpeed="12.07">
        <route edges="212"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="909" type="veh_passenger_4.65x1.90" depart="5.6" departLane="0" departPos="47.22" departSpeed="12.47">
        <route edges="189"/>
        <param key="womd_track_index" value="33"/>
    </vehicle>
    <vehicle id="2172" type="veh_passenger_4.12x2.10" depart="5.6" departLane="0" departPos="4.22" departSpeed="13.41">
        <route edges="197"/>
        <param key="womd_track_index" value="80"/>
    </vehicle>
    <vehicle id="2775" type="veh_passenger_4.20x2.05" depart="5.8" departLane="0" departPos="4.30" departSpeed="12.96">
        <route edges="186"/>
        <param key="womd_track_index" value="99"/>
    </vehicle>
    <vehicle id="1148" type="veh_passenger_4.27x1.94" depart="5.9" departLane="0" departPos="4.36" departSpeed="17.19">
        <route edges="203"/>
        <param key="womd_track_index" value="41"/>
    </vehicle>
    <vehicle id="403" type="veh_passenger_5.35x1.89" depart="6.3" departLane="0" departPos="5.45" departSpeed="18.37">
        <route edges="205"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="550" type="veh_passenger_4.94x1.83" depart="6.4" departLane="0" departPos="5.04" departSpeed="11.70">
        <route edges="185"/>
        <param key="womd_track_index" value="20"/>
    </vehicle>
    <vehicle id="3551" type="veh_passenger_5.38x1.89" depart="6.4" departLane="0" departPos="8.77" departSpeed="19.68">
        <route edges="206"/>
        <param key="womd_track_index" value="122"/>
    </vehicle>
    <vehicle id="4856" type="veh_passenger_4.42x1.98" depart="6.7" departLane="0" departPos="51.15" departSpeed="13.41">
        <route edges="230"/>
        <param key="womd_track_index" value="157"/>
    </vehicle>
    <vehicle id="2088" type="veh_passenger_4.80x2.02" depart="6.9" departLane="0" departPos="4.90" departSpeed="13.41">
        <route edges="187"/>
        <param key="womd_track_index" value="75"/>
    </vehicle>
    <vehicle id="4832" type="veh_passenger_4.53x2.10" depart="6.9" departLane="0" departPos="4.64" departSpeed="13.16">
        <route edges="198"/>
        <param key="womd_track_index" value="156"/>
    </vehicle>
    <vehicle id="1286" type="veh_passenger_5.18x1.91" depart="7.0" departLane="0" departPos="41.21" departSpeed="12.85">
        <route edges="186"/>
        <param key="womd_track_index" value="45"/>
    </vehicle>
    <vehicle id="1295" type="veh_passenger_4.12x2.10" depart="7.0" departLane="0" departPos="23.35" departSpeed="13.41">
        <route edges="197"/>
        <param key="womd_track_index" value="46"/>
    </vehicle>
    <vehicle id="1562" type="veh_passenger_4.98x2.07" depart="7.0" departLane="0" departPos="5.08" departSpeed="17.19">
        <route edges="204"/>
        <param key="womd_track_index" value="52"/>
    </vehicle>
    <vehicle id="2154" type="veh_passenger_4.76x2.11" depart="7.1" departLane="0" departPos="4.86" departSpeed="20.12">
        <route edges="193"/>
        <param key="womd_track_index" value="79"/>
    </vehicle>
    <vehicle id="4292" type="cyc_bicycle_1.80x0.81" depart="7.3" departLane="0" departPos="1.90" departSpeed="5.52">
        <route edges="193"/>
        <param key="womd_track_index" value="143"/>
    </vehicle>
    <vehicle id="2759" type="veh_passenger_5.02x1.94" depart="7.4" departLane="0" departPos="5.13" departSpeed="11.55">
        <route edges="197"/>
        <param key="womd_track_index" value="97"/>
    </vehicle>
    <vehicle id="3994" type="veh_passenger_4.69x2.02" depart="8.1" departLane="0" departPos="16.81" departSpeed="20.12">
        <route edges="239"/>
        <param key="womd_track_index" value="132"/>
    </vehicle>
    <vehicle id="4269" type="veh_passenger_4.85x2.01" depart="8.1" departLane="0" departPos="4.96" departSpeed="12.13">
        <route edges="199"/>
        <param key="womd_track_index" value="141"/>
    </vehicle>
    <vehicle id="405" type="veh_passenger_4.68x2.02" depart="8.4" departLane="0" departPos="4.78" departSpeed="11.90">
        <route edges="187"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="615" type="veh_passenger_7.72x2.32" depart="8.4" departLane="0" departPos="7.82" departSpeed="20.12">
        <route edges="192"/>
        <param key="womd_track_index" value="22"/>
    </vehicle>
    <vehicle id="2990" type="veh_passenger_4.13x1.97" depart="8.5" departLane="0" departPos="4.23" departSpeed="13.41">
        <route edges="186"/>
        <param key="womd_track_index" value="107"/>
    </vehicle>
    <vehicle id="2595" type="veh_passenger_5.22x2.11" depart="8.7" departLane="0" departPos="5.32" departSpeed="20.12">
        <route edges="203"/>
        <param key="womd_track_index" value="90"/>
    </vehicle>
    <vehicle id="422" type="veh_passenger_4.59x1.94" depart="9.0" departLane="0" departPos="2.40" departSpeed="13.41">
        <route edges="185"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
</routes>
