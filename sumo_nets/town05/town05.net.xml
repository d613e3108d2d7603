<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,330.00,330.00" origBoundary="0.00,0.00,330.00,330.00" projParameter="!"/>

    <edge id=":bn_0" function="internal">
        <lane id=":bn_0_0" index="0" disallow="pedestrian" speed="11.11" length="25.00" width="3.50" shape="177.50,228.75 152.50,228.75"/>
        <lane id=":bn_0_1" index="1" disallow="pedestrian" speed="11.11" length="25.00" width="3.50" shape="177.50,225.25 152.50,225.25"/>
        <lane id=":bn_0_2" index="2" disallow="pedestrian" speed="11.11" length="25.00" width="3.50" shape="177.50,221.75 152.50,221.75"/>
    </edge>
    <edge id=":bn_3" function="internal">
        <lane id=":bn_3_0" index="0" disallow="pedestrian" speed="9.72" length="3.85" width="3.50" shape="177.50,221.75 173.75,220.88"/>
    </edge>
    <edge id=":bn_11" function="internal">
        <lane id=":bn_11_0" index="0" disallow="pedestrian" speed="9.72" length="26.74" width="3.50" shape="173.75,220.88 171.27,220.30 166.81,215.94 164.14,208.67 163.25,198.50"/>
    </edge>
    <edge id=":bn_4" function="internal">
        <lane id=":bn_4_0" index="0" disallow="pedestrian" speed="9.19" length="18.98" width="3.50" shape="166.75,198.50 167.42,204.08 169.44,208.06 172.80,210.45 177.50,211.25"/>
    </edge>
    <edge id=":bn_5" function="internal">
        <lane id=":bn_5_0" index="0" disallow="pedestrian" speed="9.72" length="33.67" width="3.50" shape="166.75,198.50 165.86,210.20 163.19,218.56 158.73,223.58 152.50,225.25"/>
        <lane id=":bn_5_1" index="1" disallow="pedestrian" speed="9.72" length="30.59" width="3.50" shape="166.75,198.50 165.86,208.67 163.19,215.94 158.73,220.30 152.50,221.75"/>
    </edge>
    <edge id=":bn_7" function="internal">
        <lane id=":bn_7_0" index="0" disallow="pedestrian" speed="9.19" length="14.97" width="3.50" shape="152.50,211.25 157.20,210.45 160.56,208.06 162.58,204.08 162.77,202.48"/>
    </edge>
    <edge id=":bn_8" function="internal">
        <lane id=":bn_8_0" index="0" disallow="pedestrian" speed="11.11" length="25.00" width="3.50" shape="152.50,211.25 177.50,211.25"/>
        <lane id=":bn_8_1" index="1" disallow="pedestrian" speed="11.11" length="25.00" width="3.50" shape="152.50,214.75 177.50,214.75"/>
        <lane id=":bn_8_2" index="2" disallow="pedestrian" speed="11.11" length="25.00" width="3.50" shape="152.50,218.25 177.50,218.25"/>
    </edge>
    <edge id=":bn_12" function="internal">
        <lane id=":bn_12_0" index="0" disallow="pedestrian" speed="9.19" length="4.01" width="3.50" shape="162.77,202.48 163.25,198.50"/>
    </edge>
    <edge id=":bn_c0" function="crossing" crossingEdges="bn_n22 n22_bn">
        <lane id=":bn_c0_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="175.50,209.50 175.50,230.50" outlineShape="177.50,209.40 177.50,230.60 173.50,230.50 173.50,208.69 174.75,209.19"/>
    </edge>
    <edge id=":bn_c1" function="crossing" crossingEdges="bn_bs bs_bn">
        <lane id=":bn_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="161.50,200.48,-0.28 168.50,200.48,-0.28" outlineShape="161.40,198.48,-0.28 168.60,198.48,-0.28 168.75,201.86 168.92,202.47 168.92,202.48,-0.28 161.08,202.48,-0.28 161.08,202.48 161.25,201.86"/>
    </edge>
    <edge id=":bn_c2" function="crossing" crossingEdges="bn_n12 n12_bn">
        <lane id=":bn_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="154.50,230.50 154.50,209.50" outlineShape="152.50,230.60 152.50,209.40 155.25,209.19 156.50,208.69 156.50,230.50"/>
    </edge>
    <edge id=":bn_w0" function="walkingarea">
        <lane id=":bn_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="156.50,230.50 152.50,230.50 152.50,232.50 177.50,232.50 177.50,230.50 173.50,230.50"/>
    </edge>
    <edge id=":bn_w1" function="walkingarea">
        <lane id=":bn_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.57" width="4.00" shape="177.50,209.50 177.50,207.50 168.50,198.48,-0.28 168.75,201.86 169.50,204.61 170.75,206.75 172.50,208.28 174.75,209.19"/>
    </edge>
    <edge id=":bn_w2" function="walkingarea">
        <lane id=":bn_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.57" width="4.00" shape="161.50,198.48,-0.28 152.50,207.50 152.50,209.50 155.25,209.19 157.50,208.28 159.25,206.75 160.50,204.61 161.25,201.86"/>
    </edge>
    <edge id=":bs_0" function="internal">
        <lane id=":bs_0_0" index="0" disallow="pedestrian" speed="9.19" length="18.98" width="3.50" shape="163.25,18.00 162.58,12.42 160.56,8.44 157.20,6.05 152.50,5.25"/>
    </edge>
    <edge id=":bs_1" function="internal">
        <lane id=":bs_1_0" index="0" disallow="pedestrian" speed="9.72" length="27.56" width="3.50" shape="163.25,18.00 164.14,9.36 166.81,3.19 171.27,-0.52 177.50,-1.75"/>
    </edge>
    <edge id=":bs_2" function="internal">
        <lane id=":bs_2_0" index="0" disallow="pedestrian" speed="9.19" length="14.97" width="3.50" shape="177.50,5.25 172.80,6.05 169.44,8.44 167.42,12.42 167.23,14.02"/>
    </edge>
    <edge id=":bs_3" function="internal">
        <lane id=":bs_3_0" index="0" disallow="pedestrian" speed="11.11" length="25.00" width="3.50" shape="177.50,5.25 152.50,5.25"/>
        <lane id=":bs_3_1" index="1" disallow="pedestrian" speed="11.11" length="25.00" width="3.50" shape="177.50,1.75 152.50,1.75"/>
    </edge>
    <edge id=":bs_8" function="internal">
        <lane id=":bs_8_0" index="0" disallow="pedestrian" speed="9.19" length="4.01" width="3.50" shape="167.23,14.02 166.75,18.00"/>
    </edge>
    <edge id=":bs_5" function="internal">
        <lane id=":bs_5_0" index="0" disallow="pedestrian" speed="11.11" length="25.00" width="3.50" shape="152.50,-5.25 177.50,-5.25"/>
        <lane id=":bs_5_1" index="1" disallow="pedestrian" speed="11.11" length="25.00" width="3.50" shape="152.50,-1.75 177.50,-1.75"/>
    </edge>
    <edge id=":bs_7" function="internal">
        <lane id=":bs_7_0" index="0" disallow="pedestrian" speed="9.72" length="4.46" width="3.50" shape="152.50,-1.75 156.88,-0.88"/>
    </edge>
    <edge id=":bs_9" function="internal">
        <lane id=":bs_9_0" index="0" disallow="pedestrian" speed="9.72" length="23.09" width="3.50" shape="156.88,-0.88 158.73,-0.52 163.19,3.19 165.86,9.36 166.75,18.00"/>
    </edge>
    <edge id=":bs_c0" function="crossing" crossingEdges="bs_bn bn_bs">
        <lane id=":bs_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="168.50,16.02,-0.27 161.50,16.02,-0.27" outlineShape="168.60,18.02,-0.27 161.40,18.02,-0.27 161.25,14.64 161.08,14.03 161.08,14.02,-0.27 168.92,14.02,-0.27 168.92,14.01 168.75,14.64"/>
    </edge>
    <edge id=":bs_c1" function="crossing" crossingEdges="bs_n20 n20_bs">
        <lane id=":bs_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="175.50,-7.00 175.50,7.00" outlineShape="177.50,-7.10 177.50,7.10 174.75,7.31 173.50,7.81 173.50,-7.00"/>
    </edge>
    <edge id=":bs_c2" function="crossing" crossingEdges="bs_n10 n10_bs">
        <lane id=":bs_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="154.50,7.00 154.50,-7.00" outlineShape="152.50,7.10 152.50,-7.10 156.50,-7.00 156.50,7.81 155.25,7.31"/>
    </edge>
    <edge id=":bs_w0" function="walkingarea">
        <lane id=":bs_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.57" width="4.00" shape="168.50,18.02,-0.27 177.50,9.00 177.50,7.00 174.75,7.31 172.50,8.22 170.75,9.75 169.50,11.89 168.75,14.64"/>
    </edge>
    <edge id=":bs_w1" function="walkingarea">
        <lane id=":bs_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="173.50,-7.00 177.50,-7.00 177.50,-9.00 152.50,-9.00 152.50,-7.00 156.50,-7.00"/>
    </edge>
    <edge id=":bs_w2" function="walkingarea">
        <lane id=":bs_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.57" width="4.00" shape="152.50,7.00 152.50,9.00 161.50,18.02,-0.27 161.25,14.64 160.50,11.89 159.25,9.75 157.50,8.22 155.25,7.31"/>
    </edge>
    <edge id=":n00.n01_0" function="internal">
        <lane id=":n00.n01_0_0" index="0" disallow="pedestrian" speed="8.65" length="1.23" width="3.50" shape="-5.25,14.44 -5.25,14.03 -5.24,13.74 -5.22,13.46 -5.18,13.04"/>
        <lane id=":n00.n01_0_1" index="1" disallow="pedestrian" speed="8.65" length="1.23" width="3.50" shape="-1.75,14.44 -1.75,14.13 -1.74,13.91 -1.73,13.70 -1.70,13.39"/>
    </edge>
    <edge id=":n00.n01_2" function="internal">
        <lane id=":n00.n01_2_0" index="0" disallow="pedestrian" speed="8.65" length="0.54" width="3.50" shape="5.27,14.07 5.26,14.18 5.25,14.26 5.25,14.33 5.25,14.44"/>
        <lane id=":n00.n01_2_1" index="1" disallow="pedestrian" speed="8.65" length="0.54" width="3.50" shape="1.79,13.73 1.76,13.94 1.75,14.09 1.75,14.23 1.75,14.44"/>
    </edge>
    <edge id=":n00.n01_c0" function="crossing" crossingEdges="n00_n01 n01_n00">
        <lane id=":n00.n01_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="7.00,12.44 -7.00,12.44" outlineShape="7.10,14.44 -7.00,14.44 -8.91,12.67 -8.95,13.05 -8.97,13.33 -8.99,13.56 -9.00,13.79 -9.00,14.07 -9.00,14.44 -7.05,14.44 -7.00,10.44 7.00,10.44 8.61,14.41 7.01,14.25 7.00,14.37"/>
    </edge>
    <edge id=":n00.n01_w0" function="walkingarea">
        <lane id=":n00.n01_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.63" width="4.00" shape="-6.92,12.87 -8.91,12.67 -8.95,13.05 -8.97,13.33 -8.99,13.56 -9.00,13.79 -9.00,14.07 -9.00,14.44 -7.00,14.44 -7.00,14.11 -7.00,13.86 -6.99,13.66 -6.98,13.45 -6.96,13.20"/>
    </edge>
    <edge id=":n00.n01_w1" function="walkingarea">
        <lane id=":n00.n01_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="7.00,14.44 9.00,14.44 7.01,14.25 7.01,14.29 7.00,14.32 7.00,14.35 7.00,14.37 7.00,14.40"/>
    </edge>
    <edge id=":n00.n10_0" function="internal">
        <lane id=":n00.n10_0_0" index="0" disallow="pedestrian" speed="8.65" length="0.54" width="3.50" shape="14.44,5.25 14.33,5.25 14.26,5.25 14.18,5.26 14.07,5.27"/>
        <lane id=":n00.n10_0_1" index="1" disallow="pedestrian" speed="8.65" length="0.54" width="3.50" shape="14.44,1.75 14.23,1.75 14.09,1.75 13.94,1.76 13.73,1.79"/>
    </edge>
    <edge id=":n00.n10_2" function="internal">
        <lane id=":n00.n10_2_0" index="0" disallow="pedestrian" speed="8.65" length="1.23" width="3.50" shape="13.04,-5.18 13.46,-5.22 13.74,-5.24 14.03,-5.25 14.44,-5.25"/>
        <lane id=":n00.n10_2_1" index="1" disallow="pedestrian" speed="8.65" length="1.23" width="3.50" shape="13.39,-1.70 13.70,-1.73 13.91,-1.74 14.13,-1.75 14.44,-1.75"/>
    </edge>
    <edge id=":n00.n10_c0" function="crossing" crossingEdges="n00_n10 n10_n00">
        <lane id=":n00.n10_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="12.44,-7.00 12.44,7.00" outlineShape="14.44,-7.10 14.44,7.10 14.41,8.61 14.44,9.00 14.44,7.00 10.44,7.00 10.44,-7.00 12.67,-8.91 12.87,-6.92 13.20,-6.96 13.45,-6.98 13.66,-6.99 13.86,-7.00 14.11,-7.00"/>
    </edge>
    <edge id=":n00.n10_w0" function="walkingarea">
        <lane id=":n00.n10_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="14.25,7.01 14.44,9.00 14.44,7.00 14.40,7.00 14.37,7.00 14.35,7.00 14.32,7.00 14.29,7.01"/>
    </edge>
    <edge id=":n00.n10_w1" function="walkingarea">
        <lane id=":n00.n10_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.63" width="4.00" shape="14.44,-7.00 14.44,-9.00 14.07,-9.00 13.79,-9.00 13.56,-8.99 13.33,-8.97 13.05,-8.95 12.67,-8.91 12.87,-6.92 13.20,-6.96 13.45,-6.98 13.66,-6.99 13.86,-7.00 14.11,-7.00"/>
    </edge>
    <edge id=":n01_0" function="internal">
        <lane id=":n01_0_0" index="0" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="-5.25,131.50 -5.25,88.50"/>
        <lane id=":n01_0_1" index="1" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="-1.75,131.50 -1.75,88.50"/>
    </edge>
    <edge id=":n01_2" function="internal">
        <lane id=":n01_2_0" index="0" disallow="pedestrian" speed="11.11" length="37.66" width="3.50" shape="-1.75,131.50 -0.52,119.80 3.19,111.44 9.36,106.42 18.00,104.75"/>
        <lane id=":n01_2_1" index="1" disallow="pedestrian" speed="11.11" length="34.72" width="3.50" shape="-1.75,131.50 -0.52,121.33 3.19,114.06 9.36,109.70 18.00,108.25"/>
    </edge>
    <edge id=":n01_4" function="internal">
        <lane id=":n01_4_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="18.00,118.75 12.42,119.55 8.44,121.94 6.05,125.92 5.82,127.50"/>
        <lane id=":n01_4_1" index="1" disallow="pedestrian" speed="10.72" length="22.17" width="3.50" shape="18.00,115.25 10.89,116.27 5.81,119.31 2.77,124.39 2.32,127.50"/>
    </edge>
    <edge id=":n01_6" function="internal">
        <lane id=":n01_6_0" index="0" disallow="pedestrian" speed="11.11" length="34.72" width="3.50" shape="18.00,111.75 9.36,110.30 3.19,105.94 -0.52,98.67 -1.75,88.50"/>
    </edge>
    <edge id=":n01_11" function="internal">
        <lane id=":n01_11_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="5.82,127.50 5.25,131.50"/>
        <lane id=":n01_11_1" index="1" disallow="pedestrian" speed="10.72" length="4.04" width="3.50" shape="2.32,127.50 1.75,131.50"/>
    </edge>
    <edge id=":n01_7" function="internal">
        <lane id=":n01_7_0" index="0" disallow="pedestrian" speed="9.55" length="20.56" width="3.50" shape="5.25,88.50 6.05,94.08 8.44,98.06 12.42,100.45 18.00,101.25"/>
        <lane id=":n01_7_1" index="1" disallow="pedestrian" speed="10.72" length="26.21" width="3.50" shape="1.75,88.50 2.77,95.61 5.81,100.69 10.89,103.73 18.00,104.75"/>
    </edge>
    <edge id=":n01_9" function="internal">
        <lane id=":n01_9_0" index="0" disallow="pedestrian" speed="11.11" length="43.07" width="3.50" shape="1.75,88.50 5.25,131.50"/>
        <lane id=":n01_9_1" index="1" disallow="pedestrian" speed="11.11" length="43.07" width="3.50" shape="1.75,88.50 1.75,131.50"/>
    </edge>
    <edge id=":n01_c0" function="crossing" crossingEdges="n01_n02 n02_n01">
        <lane id=":n01_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="7.00,129.50 -7.00,129.50" outlineShape="7.10,131.50 -7.10,131.50 -7.00,127.50 7.52,127.50 7.31,128.14"/>
    </edge>
    <edge id=":n01_c1" function="crossing" crossingEdges="n01_n11 n11_n01">
        <lane id=":n01_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="16.00,99.50 16.00,120.50" outlineShape="18.00,99.40 18.00,120.60 14.64,120.81 14.00,121.02 14.00,98.98 14.64,99.19"/>
    </edge>
    <edge id=":n01_c2" function="crossing" crossingEdges="n01_n00 n00_n01">
        <lane id=":n01_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="-7.00,90.50 7.00,90.50" outlineShape="-7.10,88.50 7.10,88.50 7.31,91.86 7.52,92.50 -7.00,92.50"/>
    </edge>
    <edge id=":n01_w0" function="walkingarea">
        <lane id=":n01_w0_0" index="0" allow="pedestrian" speed="2.78" length="28.08" width="4.00" shape="-7.00,92.50 -7.00,88.50 -9.00,88.50 -9.00,131.50 -7.00,131.50 -7.00,127.50"/>
    </edge>
    <edge id=":n01_w1" function="walkingarea">
        <lane id=":n01_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="7.00,131.50 9.00,131.50 18.00,122.50 18.00,120.50 14.64,120.81 11.89,121.72 9.75,123.25 8.22,125.39 7.31,128.14"/>
    </edge>
    <edge id=":n01_w2" function="walkingarea">
        <lane id=":n01_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="18.00,99.50 18.00,97.50 9.00,88.50 7.00,88.50 7.31,91.86 8.22,94.61 9.75,96.75 11.89,98.28 14.64,99.19"/>
    </edge>
    <edge id=":n02_0" function="internal">
        <lane id=":n02_0_0" index="0" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="-5.25,241.50 -5.25,198.50"/>
        <lane id=":n02_0_1" index="1" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="-1.75,241.50 -1.75,198.50"/>
    </edge>
    <edge id=":n02_2" function="internal">
        <lane id=":n02_2_0" index="0" disallow="pedestrian" speed="11.11" length="37.66" width="3.50" shape="-1.75,241.50 -0.52,229.80 3.19,221.44 9.36,216.42 18.00,214.75"/>
        <lane id=":n02_2_1" index="1" disallow="pedestrian" speed="11.11" length="34.72" width="3.50" shape="-1.75,241.50 -0.52,231.33 3.19,224.06 9.36,219.70 18.00,218.25"/>
    </edge>
    <edge id=":n02_4" function="internal">
        <lane id=":n02_4_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="18.00,228.75 12.42,229.55 8.44,231.94 6.05,235.92 5.82,237.50"/>
        <lane id=":n02_4_1" index="1" disallow="pedestrian" speed="10.72" length="22.17" width="3.50" shape="18.00,225.25 10.89,226.27 5.81,229.31 2.77,234.39 2.32,237.50"/>
    </edge>
    <edge id=":n02_6" function="internal">
        <lane id=":n02_6_0" index="0" disallow="pedestrian" speed="11.11" length="34.72" width="3.50" shape="18.00,221.75 9.36,220.30 3.19,215.94 -0.52,208.67 -1.75,198.50"/>
    </edge>
    <edge id=":n02_11" function="internal">
        <lane id=":n02_11_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="5.82,237.50 5.25,241.50"/>
        <lane id=":n02_11_1" index="1" disallow="pedestrian" speed="10.72" length="4.04" width="3.50" shape="2.32,237.50 1.75,241.50"/>
    </edge>
    <edge id=":n02_7" function="internal">
        <lane id=":n02_7_0" index="0" disallow="pedestrian" speed="9.55" length="20.56" width="3.50" shape="5.25,198.50 6.05,204.08 8.44,208.06 12.42,210.45 18.00,211.25"/>
        <lane id=":n02_7_1" index="1" disallow="pedestrian" speed="10.72" length="26.21" width="3.50" shape="1.75,198.50 2.77,205.61 5.81,210.69 10.89,213.73 18.00,214.75"/>
    </edge>
    <edge id=":n02_9" function="internal">
        <lane id=":n02_9_0" index="0" disallow="pedestrian" speed="11.11" length="43.07" width="3.50" shape="1.75,198.50 5.25,241.50"/>
        <lane id=":n02_9_1" index="1" disallow="pedestrian" speed="11.11" length="43.07" width="3.50" shape="1.75,198.50 1.75,241.50"/>
    </edge>
    <edge id=":n02_c0" function="crossing" crossingEdges="n02_n03 n03_n02">
        <lane id=":n02_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="7.00,239.50 -7.00,239.50" outlineShape="7.10,241.50 -7.10,241.50 -7.00,237.50 7.52,237.50 7.31,238.14"/>
    </edge>
    <edge id=":n02_c1" function="crossing" crossingEdges="n02_n12 n12_n02">
        <lane id=":n02_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="16.00,209.50 16.00,230.50" outlineShape="18.00,209.40 18.00,230.60 14.64,230.81 14.00,231.02 14.00,208.98 14.64,209.19"/>
    </edge>
    <edge id=":n02_c2" function="crossing" crossingEdges="n02_n01 n01_n02">
        <lane id=":n02_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="-7.00,200.50 7.00,200.50" outlineShape="-7.10,198.50 7.10,198.50 7.31,201.86 7.52,202.50 -7.00,202.50"/>
    </edge>
    <edge id=":n02_w0" function="walkingarea">
        <lane id=":n02_w0_0" index="0" allow="pedestrian" speed="2.78" length="28.08" width="4.00" shape="-7.00,202.50 -7.00,198.50 -9.00,198.50 -9.00,241.50 -7.00,241.50 -7.00,237.50"/>
    </edge>
    <edge id=":n02_w1" function="walkingarea">
        <lane id=":n02_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="7.00,241.50 9.00,241.50 18.00,232.50 18.00,230.50 14.64,230.81 11.89,231.72 9.75,233.25 8.22,235.39 7.31,238.14"/>
    </edge>
    <edge id=":n02_w2" function="walkingarea">
        <lane id=":n02_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="18.00,209.50 18.00,207.50 9.00,198.50 7.00,198.50 7.31,201.86 8.22,204.61 9.75,206.75 11.89,208.28 14.64,209.19"/>
    </edge>
    <edge id=":n03.n02_0" function="internal">
        <lane id=":n03.n02_0_0" index="0" disallow="pedestrian" speed="8.65" length="1.23" width="3.50" shape="-5.18,316.96 -5.22,316.54 -5.24,316.26 -5.25,315.97 -5.25,315.56"/>
        <lane id=":n03.n02_0_1" index="1" disallow="pedestrian" speed="8.65" length="1.23" width="3.50" shape="-1.70,316.61 -1.73,316.30 -1.74,316.09 -1.75,315.87 -1.75,315.56"/>
    </edge>
    <edge id=":n03.n02_2" function="internal">
        <lane id=":n03.n02_2_0" index="0" disallow="pedestrian" speed="8.65" length="0.54" width="3.50" shape="5.25,315.56 5.25,315.67 5.25,315.74 5.26,315.82 5.27,315.93"/>
        <lane id=":n03.n02_2_1" index="1" disallow="pedestrian" speed="8.65" length="0.54" width="3.50" shape="1.75,315.56 1.75,315.77 1.75,315.91 1.76,316.06 1.79,316.27"/>
    </edge>
    <edge id=":n03.n02_c0" function="crossing" crossingEdges="n03.n02.n13 n03.n13.n02">
        <lane id=":n03.n02_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="6.81,313.76 -7.12,315.14" outlineShape="7.11,315.74 -6.92,317.13 -9.00,315.56 -9.00,315.93 -9.00,316.21 -8.99,316.44 -8.97,316.67 -8.95,316.95 -8.91,317.33 -6.92,317.13 -7.32,313.15 6.62,311.77 8.61,315.56 7.00,315.56 7.00,315.68"/>
    </edge>
    <edge id=":n03.n02_w0" function="walkingarea">
        <lane id=":n03.n02_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.63" width="4.00" shape="-7.00,315.56 -9.00,315.56 -9.00,315.93 -9.00,316.21 -8.99,316.44 -8.97,316.67 -8.95,316.95 -8.91,317.33 -6.92,317.13 -6.96,316.80 -6.98,316.55 -6.99,316.34 -7.00,316.14 -7.00,315.89"/>
    </edge>
    <edge id=":n03.n02_w1" function="walkingarea">
        <lane id=":n03.n02_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="7.01,315.75 9.00,315.56 7.00,315.56 7.00,315.60 7.00,315.63 7.00,315.65 7.00,315.68 7.01,315.71"/>
    </edge>
    <edge id=":n03.n13_0" function="internal">
        <lane id=":n03.n13_0_0" index="0" disallow="pedestrian" speed="8.65" length="1.23" width="3.50" shape="14.44,335.25 14.03,335.25 13.74,335.24 13.46,335.22 13.04,335.18"/>
        <lane id=":n03.n13_0_1" index="1" disallow="pedestrian" speed="8.65" length="1.23" width="3.50" shape="14.44,331.75 14.13,331.75 13.91,331.74 13.70,331.73 13.39,331.70"/>
    </edge>
    <edge id=":n03.n13_2" function="internal">
        <lane id=":n03.n13_2_0" index="0" disallow="pedestrian" speed="8.65" length="0.54" width="3.50" shape="14.07,324.73 14.18,324.74 14.26,324.75 14.33,324.75 14.44,324.75"/>
        <lane id=":n03.n13_2_1" index="1" disallow="pedestrian" speed="8.65" length="0.54" width="3.50" shape="13.73,328.21 13.94,328.24 14.09,328.25 14.23,328.25 14.44,328.25"/>
    </edge>
    <edge id=":n03.n13_c0" function="crossing" crossingEdges="n03_n13 n13_n03">
        <lane id=":n03.n13_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="12.44,323.00 12.44,337.00" outlineShape="14.44,323.00 14.44,337.00 12.67,338.91 13.05,338.95 13.33,338.97 13.56,338.99 13.79,339.00 14.07,339.00 14.44,339.00 14.44,337.05 10.44,337.00 10.44,323.00 14.41,321.39 14.25,322.99"/>
    </edge>
    <edge id=":n03.n13_w0" function="walkingarea">
        <lane id=":n03.n13_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.63" width="4.00" shape="12.87,336.92 12.67,338.91 13.05,338.95 13.33,338.97 13.56,338.99 13.79,339.00 14.07,339.00 14.44,339.00 14.44,337.00 14.11,337.00 13.86,337.00 13.66,336.99 13.45,336.98 13.20,336.96"/>
    </edge>
    <edge id=":n03.n13_w1" function="walkingarea">
        <lane id=":n03.n13_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="14.44,323.00 14.44,321.00 14.25,322.99 14.29,322.99 14.32,323.00 14.35,323.00 14.37,323.00 14.40,323.00"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" disallow="pedestrian" speed="9.55" length="20.56" width="3.50" shape="104.75,18.00 103.95,12.42 101.56,8.44 97.58,6.05 92.00,5.25"/>
    </edge>
    <edge id=":n10_1" function="internal">
        <lane id=":n10_1_0" index="0" disallow="pedestrian" speed="11.11" length="31.85" width="3.50" shape="108.25,18.00 109.48,9.36 113.19,3.19 119.36,-0.52 128.00,-1.75"/>
    </edge>
    <edge id=":n10_2" function="internal">
        <lane id=":n10_2_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="128.00,5.25 122.42,6.05 118.44,8.44 116.05,12.42 115.82,14.00"/>
    </edge>
    <edge id=":n10_3" function="internal">
        <lane id=":n10_3_0" index="0" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="128.00,5.25 92.00,5.25"/>
        <lane id=":n10_3_1" index="1" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="128.00,1.75 92.00,1.75"/>
    </edge>
    <edge id=":n10_8" function="internal">
        <lane id=":n10_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="115.82,14.00 115.25,18.00"/>
    </edge>
    <edge id=":n10_5" function="internal">
        <lane id=":n10_5_0" index="0" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="92.00,-5.25 128.00,-5.25"/>
        <lane id=":n10_5_1" index="1" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="92.00,-1.75 128.00,-1.75"/>
    </edge>
    <edge id=":n10_7" function="internal">
        <lane id=":n10_7_0" index="0" disallow="pedestrian" speed="11.11" length="6.07" width="3.50" shape="92.00,-1.75 98.01,-0.89"/>
    </edge>
    <edge id=":n10_9" function="internal">
        <lane id=":n10_9_0" index="0" disallow="pedestrian" speed="11.11" length="25.78" width="3.50" shape="98.01,-0.89 100.64,-0.52 106.81,3.19 110.52,9.36 111.75,18.00"/>
    </edge>
    <edge id=":n10_c0" function="crossing" crossingEdges="n10_n11 n11_n10">
        <lane id=":n10_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="117.00,16.00 103.00,16.00" outlineShape="117.10,18.00 102.90,18.00 102.69,14.64 102.48,14.00 117.52,14.00 117.31,14.64"/>
    </edge>
    <edge id=":n10_c1" function="crossing" crossingEdges="n10_bs bs_n10">
        <lane id=":n10_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="126.00,-7.00 126.00,7.00" outlineShape="128.00,-7.10 128.00,7.10 124.64,7.31 124.00,7.52 124.00,-7.00"/>
    </edge>
    <edge id=":n10_c2" function="crossing" crossingEdges="n10_n00 n00_n10">
        <lane id=":n10_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="94.00,7.00 94.00,-7.00" outlineShape="92.00,7.10 92.00,-7.10 96.00,-7.00 96.00,7.52 95.36,7.31"/>
    </edge>
    <edge id=":n10_w0" function="walkingarea">
        <lane id=":n10_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="92.00,7.00 92.00,9.00 101.00,18.00 103.00,18.00 102.69,14.64 101.78,11.89 100.25,9.75 98.11,8.22 95.36,7.31"/>
    </edge>
    <edge id=":n10_w1" function="walkingarea">
        <lane id=":n10_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="117.00,18.00 119.00,18.00 128.00,9.00 128.00,7.00 124.64,7.31 121.89,8.22 119.75,9.75 118.22,11.89 117.31,14.64"/>
    </edge>
    <edge id=":n10_w2" function="walkingarea">
        <lane id=":n10_w2_0" index="0" allow="pedestrian" speed="2.78" length="23.42" width="4.00" shape="124.00,-7.00 128.00,-7.00 128.00,-9.00 92.00,-9.00 92.00,-7.00 96.00,-7.00"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="104.75,131.50 103.95,125.92 101.56,121.94 97.58,119.55 96.00,119.32"/>
    </edge>
    <edge id=":n11_1" function="internal">
        <lane id=":n11_1_0" index="0" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="104.75,131.50 104.75,88.50"/>
        <lane id=":n11_1_1" index="1" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="108.25,131.50 108.25,88.50"/>
    </edge>
    <edge id=":n11_3" function="internal">
        <lane id=":n11_3_0" index="0" disallow="pedestrian" speed="11.11" length="7.11" width="3.50" shape="108.25,131.50 109.11,124.44"/>
    </edge>
    <edge id=":n11_18" function="internal">
        <lane id=":n11_18_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="96.00,119.32 92.00,118.75"/>
    </edge>
    <edge id=":n11_19" function="internal">
        <lane id=":n11_19_0" index="0" disallow="pedestrian" speed="11.11" length="27.61" width="3.50" shape="109.11,124.44 109.48,121.33 113.19,114.06 119.36,109.70 128.00,108.25"/>
    </edge>
    <edge id=":n11_4" function="internal">
        <lane id=":n11_4_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="128.00,118.75 122.42,119.55 118.44,121.94 116.05,125.92 115.82,127.50"/>
    </edge>
    <edge id=":n11_5" function="internal">
        <lane id=":n11_5_0" index="0" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="128.00,118.75 92.00,118.75"/>
        <lane id=":n11_5_1" index="1" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="128.00,115.25 92.00,115.25"/>
        <lane id=":n11_5_2" index="2" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="128.00,111.75 92.00,111.75"/>
    </edge>
    <edge id=":n11_8" function="internal">
        <lane id=":n11_8_0" index="0" disallow="pedestrian" speed="11.11" length="5.20" width="3.50" shape="128.00,111.75 122.87,110.89"/>
    </edge>
    <edge id=":n11_20" function="internal">
        <lane id=":n11_20_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="115.82,127.50 115.25,131.50"/>
    </edge>
    <edge id=":n11_21" function="internal">
        <lane id=":n11_21_0" index="0" disallow="pedestrian" speed="11.11" length="29.52" width="3.50" shape="122.87,110.89 119.36,110.30 113.19,105.94 109.48,98.67 108.25,88.50"/>
    </edge>
    <edge id=":n11_9" function="internal">
        <lane id=":n11_9_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="115.25,88.50 116.05,94.08 118.44,98.06 122.42,100.45 124.00,100.68"/>
    </edge>
    <edge id=":n11_10" function="internal">
        <lane id=":n11_10_0" index="0" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="115.25,88.50 115.25,131.50"/>
        <lane id=":n11_10_1" index="1" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="111.75,88.50 111.75,131.50"/>
    </edge>
    <edge id=":n11_12" function="internal">
        <lane id=":n11_12_0" index="0" disallow="pedestrian" speed="11.11" length="7.11" width="3.50" shape="111.75,88.50 110.89,95.56"/>
    </edge>
    <edge id=":n11_22" function="internal">
        <lane id=":n11_22_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="124.00,100.68 128.00,101.25"/>
    </edge>
    <edge id=":n11_23" function="internal">
        <lane id=":n11_23_0" index="0" disallow="pedestrian" speed="11.11" length="27.61" width="3.50" shape="110.89,95.56 110.52,98.67 106.81,105.94 100.64,110.30 92.00,111.75"/>
    </edge>
    <edge id=":n11_13" function="internal">
        <lane id=":n11_13_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="92.00,101.25 97.58,100.45 101.56,98.06 103.95,94.08 104.18,92.50"/>
    </edge>
    <edge id=":n11_14" function="internal">
        <lane id=":n11_14_0" index="0" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="92.00,101.25 128.00,101.25"/>
        <lane id=":n11_14_1" index="1" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="92.00,104.75 128.00,104.75"/>
        <lane id=":n11_14_2" index="2" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="92.00,108.25 128.00,108.25"/>
    </edge>
    <edge id=":n11_17" function="internal">
        <lane id=":n11_17_0" index="0" disallow="pedestrian" speed="11.11" length="5.20" width="3.50" shape="92.00,108.25 97.13,109.11"/>
    </edge>
    <edge id=":n11_24" function="internal">
        <lane id=":n11_24_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="104.18,92.50 104.75,88.50"/>
    </edge>
    <edge id=":n11_25" function="internal">
        <lane id=":n11_25_0" index="0" disallow="pedestrian" speed="11.11" length="29.52" width="3.50" shape="97.13,109.11 100.64,109.70 106.81,114.06 110.52,121.33 111.75,131.50"/>
    </edge>
    <edge id=":n11_c0" function="crossing" crossingEdges="n11_n12 n12_n11">
        <lane id=":n11_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="117.00,129.50 103.00,129.50" outlineShape="117.10,131.50 102.90,131.50 102.69,128.14 102.48,127.50 117.52,127.50 117.31,128.14"/>
    </edge>
    <edge id=":n11_c1" function="crossing" crossingEdges="n11_n21 n21_n11">
        <lane id=":n11_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="126.00,99.50 126.00,120.50" outlineShape="128.00,99.40 128.00,120.60 124.64,120.81 124.00,121.02 124.00,98.98 124.64,99.19"/>
    </edge>
    <edge id=":n11_c2" function="crossing" crossingEdges="n11_n10 n10_n11">
        <lane id=":n11_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="103.00,90.50 117.00,90.50" outlineShape="102.90,88.50 117.10,88.50 117.31,91.86 117.52,92.50 102.48,92.50 102.69,91.86"/>
    </edge>
    <edge id=":n11_c3" function="crossing" crossingEdges="n11_n01 n01_n11">
        <lane id=":n11_c3_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="94.00,120.50 94.00,99.50" outlineShape="92.00,120.60 92.00,99.40 95.36,99.19 96.00,98.98 96.00,121.02 95.36,120.81"/>
    </edge>
    <edge id=":n11_w0" function="walkingarea">
        <lane id=":n11_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="92.00,120.50 92.00,122.50 101.00,131.50 103.00,131.50 102.69,128.14 101.78,125.39 100.25,123.25 98.11,121.72 95.36,120.81"/>
    </edge>
    <edge id=":n11_w1" function="walkingarea">
        <lane id=":n11_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="117.00,131.50 119.00,131.50 128.00,122.50 128.00,120.50 124.64,120.81 121.89,121.72 119.75,123.25 118.22,125.39 117.31,128.14"/>
    </edge>
    <edge id=":n11_w2" function="walkingarea">
        <lane id=":n11_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="128.00,99.50 128.00,97.50 119.00,88.50 117.00,88.50 117.31,91.86 118.22,94.61 119.75,96.75 121.89,98.28 124.64,99.19"/>
    </edge>
    <edge id=":n11_w3" function="walkingarea">
        <lane id=":n11_w3_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="103.00,88.50 101.00,88.50 92.00,97.50 92.00,99.50 95.36,99.19 98.11,98.28 100.25,96.75 101.78,94.61 102.69,91.86"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="104.75,241.50 103.95,235.92 101.56,231.94 97.58,229.55 96.00,229.32"/>
    </edge>
    <edge id=":n12_1" function="internal">
        <lane id=":n12_1_0" index="0" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="104.75,241.50 104.75,198.50"/>
        <lane id=":n12_1_1" index="1" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="108.25,241.50 108.25,198.50"/>
    </edge>
    <edge id=":n12_3" function="internal">
        <lane id=":n12_3_0" index="0" disallow="pedestrian" speed="11.11" length="7.11" width="3.50" shape="108.25,241.50 109.11,234.44"/>
    </edge>
    <edge id=":n12_18" function="internal">
        <lane id=":n12_18_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="96.00,229.32 92.00,228.75"/>
    </edge>
    <edge id=":n12_19" function="internal">
        <lane id=":n12_19_0" index="0" disallow="pedestrian" speed="11.11" length="27.61" width="3.50" shape="109.11,234.44 109.48,231.33 113.19,224.06 119.36,219.70 128.00,218.25"/>
    </edge>
    <edge id=":n12_4" function="internal">
        <lane id=":n12_4_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="128.00,228.75 122.42,229.55 118.44,231.94 116.05,235.92 115.82,237.50"/>
    </edge>
    <edge id=":n12_5" function="internal">
        <lane id=":n12_5_0" index="0" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="128.00,228.75 92.00,228.75"/>
        <lane id=":n12_5_1" index="1" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="128.00,225.25 92.00,225.25"/>
        <lane id=":n12_5_2" index="2" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="128.00,221.75 92.00,221.75"/>
    </edge>
    <edge id=":n12_8" function="internal">
        <lane id=":n12_8_0" index="0" disallow="pedestrian" speed="11.11" length="5.20" width="3.50" shape="128.00,221.75 122.87,220.89"/>
    </edge>
    <edge id=":n12_20" function="internal">
        <lane id=":n12_20_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="115.82,237.50 115.25,241.50"/>
    </edge>
    <edge id=":n12_21" function="internal">
        <lane id=":n12_21_0" index="0" disallow="pedestrian" speed="11.11" length="29.52" width="3.50" shape="122.87,220.89 119.36,220.30 113.19,215.94 109.48,208.67 108.25,198.50"/>
    </edge>
    <edge id=":n12_9" function="internal">
        <lane id=":n12_9_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="115.25,198.50 116.05,204.08 118.44,208.06 122.42,210.45 124.00,210.68"/>
    </edge>
    <edge id=":n12_10" function="internal">
        <lane id=":n12_10_0" index="0" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="115.25,198.50 115.25,241.50"/>
        <lane id=":n12_10_1" index="1" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="111.75,198.50 111.75,241.50"/>
    </edge>
    <edge id=":n12_12" function="internal">
        <lane id=":n12_12_0" index="0" disallow="pedestrian" speed="11.11" length="7.11" width="3.50" shape="111.75,198.50 110.89,205.56"/>
    </edge>
    <edge id=":n12_22" function="internal">
        <lane id=":n12_22_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="124.00,210.68 128.00,211.25"/>
    </edge>
    <edge id=":n12_23" function="internal">
        <lane id=":n12_23_0" index="0" disallow="pedestrian" speed="11.11" length="27.61" width="3.50" shape="110.89,205.56 110.52,208.67 106.81,215.94 100.64,220.30 92.00,221.75"/>
    </edge>
    <edge id=":n12_13" function="internal">
        <lane id=":n12_13_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="92.00,211.25 97.58,210.45 101.56,208.06 103.95,204.08 104.18,202.50"/>
    </edge>
    <edge id=":n12_14" function="internal">
        <lane id=":n12_14_0" index="0" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="92.00,211.25 128.00,211.25"/>
        <lane id=":n12_14_1" index="1" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="92.00,214.75 128.00,214.75"/>
        <lane id=":n12_14_2" index="2" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="92.00,218.25 128.00,218.25"/>
    </edge>
    <edge id=":n12_17" function="internal">
        <lane id=":n12_17_0" index="0" disallow="pedestrian" speed="11.11" length="5.20" width="3.50" shape="92.00,218.25 97.13,219.11"/>
    </edge>
    <edge id=":n12_24" function="internal">
        <lane id=":n12_24_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="104.18,202.50 104.75,198.50"/>
    </edge>
    <edge id=":n12_25" function="internal">
        <lane id=":n12_25_0" index="0" disallow="pedestrian" speed="11.11" length="29.52" width="3.50" shape="97.13,219.11 100.64,219.70 106.81,224.06 110.52,231.33 111.75,241.50"/>
    </edge>
    <edge id=":n12_c0" function="crossing" crossingEdges="n12_n13 n13_n12">
        <lane id=":n12_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="117.00,239.50 103.00,239.50" outlineShape="117.10,241.50 102.90,241.50 102.69,238.14 102.48,237.50 117.52,237.50 117.31,238.14"/>
    </edge>
    <edge id=":n12_c1" function="crossing" crossingEdges="n12_bn bn_n12">
        <lane id=":n12_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="126.00,209.50 126.00,230.50" outlineShape="128.00,209.40 128.00,230.60 124.64,230.81 124.00,231.02 124.00,208.98 124.64,209.19"/>
    </edge>
    <edge id=":n12_c2" function="crossing" crossingEdges="n12_n11 n11_n12">
        <lane id=":n12_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="103.00,200.50 117.00,200.50" outlineShape="102.90,198.50 117.10,198.50 117.31,201.86 117.52,202.50 102.48,202.50 102.69,201.86"/>
    </edge>
    <edge id=":n12_c3" function="crossing" crossingEdges="n12_n02 n02_n12">
        <lane id=":n12_c3_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="94.00,230.50 94.00,209.50" outlineShape="92.00,230.60 92.00,209.40 95.36,209.19 96.00,208.98 96.00,231.02 95.36,230.81"/>
    </edge>
    <edge id=":n12_w0" function="walkingarea">
        <lane id=":n12_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="92.00,230.50 92.00,232.50 101.00,241.50 103.00,241.50 102.69,238.14 101.78,235.39 100.25,233.25 98.11,231.72 95.36,230.81"/>
    </edge>
    <edge id=":n12_w1" function="walkingarea">
        <lane id=":n12_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="117.00,241.50 119.00,241.50 128.00,232.50 128.00,230.50 124.64,230.81 121.89,231.72 119.75,233.25 118.22,235.39 117.31,238.14"/>
    </edge>
    <edge id=":n12_w2" function="walkingarea">
        <lane id=":n12_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="128.00,209.50 128.00,207.50 119.00,198.50 117.00,198.50 117.31,201.86 118.22,204.61 119.75,206.75 121.89,208.28 124.64,209.19"/>
    </edge>
    <edge id=":n12_w3" function="walkingarea">
        <lane id=":n12_w3_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="103.00,198.50 101.00,198.50 92.00,207.50 92.00,209.50 95.36,209.19 98.11,208.28 100.25,206.75 101.78,204.61 102.69,201.86"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="128.00,335.25 92.00,335.25"/>
        <lane id=":n13_0_1" index="1" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="128.00,331.75 92.00,331.75"/>
    </edge>
    <edge id=":n13_2" function="internal">
        <lane id=":n13_2_0" index="0" disallow="pedestrian" speed="11.11" length="6.07" width="3.50" shape="128.00,331.75 121.99,330.89"/>
    </edge>
    <edge id=":n13_8" function="internal">
        <lane id=":n13_8_0" index="0" disallow="pedestrian" speed="11.11" length="25.78" width="3.50" shape="121.99,330.89 119.36,330.52 113.19,326.81 109.48,320.64 108.25,312.00"/>
    </edge>
    <edge id=":n13_3" function="internal">
        <lane id=":n13_3_0" index="0" disallow="pedestrian" speed="9.55" length="20.56" width="3.50" shape="115.25,312.00 116.05,317.58 118.44,321.56 122.42,323.95 128.00,324.75"/>
    </edge>
    <edge id=":n13_4" function="internal">
        <lane id=":n13_4_0" index="0" disallow="pedestrian" speed="11.11" length="31.85" width="3.50" shape="111.75,312.00 110.52,320.64 106.81,326.81 100.64,330.52 92.00,331.75"/>
    </edge>
    <edge id=":n13_5" function="internal">
        <lane id=":n13_5_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="92.00,324.75 97.58,323.95 101.56,321.56 103.95,317.58 104.18,316.00"/>
    </edge>
    <edge id=":n13_6" function="internal">
        <lane id=":n13_6_0" index="0" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="92.00,324.75 128.00,324.75"/>
        <lane id=":n13_6_1" index="1" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="92.00,328.25 128.00,328.25"/>
    </edge>
    <edge id=":n13_9" function="internal">
        <lane id=":n13_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="104.18,316.00 104.75,312.00"/>
    </edge>
    <edge id=":n13_c0" function="crossing" crossingEdges="n13_n23 n23_n13">
        <lane id=":n13_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="126.00,323.00 126.00,337.00" outlineShape="128.00,323.00 128.00,337.00 124.00,337.00 124.00,322.48 124.64,322.69"/>
    </edge>
    <edge id=":n13_c1" function="crossing" crossingEdges="n13_n12 n12_n13">
        <lane id=":n13_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="103.00,314.00 117.00,314.00" outlineShape="102.90,312.00 117.10,312.00 117.31,315.36 117.52,316.00 102.48,316.00 102.69,315.36"/>
    </edge>
    <edge id=":n13_c2" function="crossing" crossingEdges="n13_n03 n03_n13">
        <lane id=":n13_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="94.00,337.00 94.00,323.00" outlineShape="92.00,337.00 92.00,323.00 95.36,322.69 96.00,322.48 96.00,337.00"/>
    </edge>
    <edge id=":n13_w0" function="walkingarea">
        <lane id=":n13_w0_0" index="0" allow="pedestrian" speed="2.78" length="23.42" width="4.00" shape="96.00,337.00 92.00,337.00 92.00,339.00 128.00,339.00 128.00,337.00 124.00,337.00"/>
    </edge>
    <edge id=":n13_w1" function="walkingarea">
        <lane id=":n13_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="128.00,323.00 128.00,321.00 119.00,312.00 117.00,312.00 117.31,315.36 118.22,318.11 119.75,320.25 121.89,321.78 124.64,322.69"/>
    </edge>
    <edge id=":n13_w2" function="walkingarea">
        <lane id=":n13_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="103.00,312.00 101.00,312.00 92.00,321.00 92.00,323.00 95.36,322.69 98.11,321.78 100.25,320.25 101.78,318.11 102.69,315.36"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" disallow="pedestrian" speed="9.55" length="20.56" width="3.50" shape="214.75,18.00 213.95,12.42 211.56,8.44 207.58,6.05 202.00,5.25"/>
    </edge>
    <edge id=":n20_1" function="internal">
        <lane id=":n20_1_0" index="0" disallow="pedestrian" speed="11.11" length="31.85" width="3.50" shape="218.25,18.00 219.48,9.36 223.19,3.19 229.36,-0.52 238.00,-1.75"/>
    </edge>
    <edge id=":n20_2" function="internal">
        <lane id=":n20_2_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="238.00,5.25 232.42,6.05 228.44,8.44 226.05,12.42 225.82,14.00"/>
    </edge>
    <edge id=":n20_3" function="internal">
        <lane id=":n20_3_0" index="0" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="238.00,5.25 202.00,5.25"/>
        <lane id=":n20_3_1" index="1" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="238.00,1.75 202.00,1.75"/>
    </edge>
    <edge id=":n20_8" function="internal">
        <lane id=":n20_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="225.82,14.00 225.25,18.00"/>
    </edge>
    <edge id=":n20_5" function="internal">
        <lane id=":n20_5_0" index="0" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="202.00,-5.25 238.00,-5.25"/>
        <lane id=":n20_5_1" index="1" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="202.00,-1.75 238.00,-1.75"/>
    </edge>
    <edge id=":n20_7" function="internal">
        <lane id=":n20_7_0" index="0" disallow="pedestrian" speed="11.11" length="6.07" width="3.50" shape="202.00,-1.75 208.01,-0.89"/>
    </edge>
    <edge id=":n20_9" function="internal">
        <lane id=":n20_9_0" index="0" disallow="pedestrian" speed="11.11" length="25.78" width="3.50" shape="208.01,-0.89 210.64,-0.52 216.81,3.19 220.52,9.36 221.75,18.00"/>
    </edge>
    <edge id=":n20_c0" function="crossing" crossingEdges="n20_n21 n21_n20">
        <lane id=":n20_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="227.00,16.00 213.00,16.00" outlineShape="227.10,18.00 212.90,18.00 212.69,14.64 212.48,14.00 227.52,14.00 227.31,14.64"/>
    </edge>
    <edge id=":n20_c1" function="crossing" crossingEdges="n20_n30 n30_n20">
        <lane id=":n20_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="236.00,-7.00 236.00,7.00" outlineShape="238.00,-7.10 238.00,7.10 234.64,7.31 234.00,7.52 234.00,-7.00"/>
    </edge>
    <edge id=":n20_c2" function="crossing" crossingEdges="n20_bs bs_n20">
        <lane id=":n20_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="204.00,7.00 204.00,-7.00" outlineShape="202.00,7.10 202.00,-7.10 206.00,-7.00 206.00,7.52 205.36,7.31"/>
    </edge>
    <edge id=":n20_w0" function="walkingarea">
        <lane id=":n20_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="202.00,7.00 202.00,9.00 211.00,18.00 213.00,18.00 212.69,14.64 211.78,11.89 210.25,9.75 208.11,8.22 205.36,7.31"/>
    </edge>
    <edge id=":n20_w1" function="walkingarea">
        <lane id=":n20_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="227.00,18.00 229.00,18.00 238.00,9.00 238.00,7.00 234.64,7.31 231.89,8.22 229.75,9.75 228.22,11.89 227.31,14.64"/>
    </edge>
    <edge id=":n20_w2" function="walkingarea">
        <lane id=":n20_w2_0" index="0" allow="pedestrian" speed="2.78" length="23.42" width="4.00" shape="234.00,-7.00 238.00,-7.00 238.00,-9.00 202.00,-9.00 202.00,-7.00 206.00,-7.00"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="214.75,131.50 213.95,125.92 211.56,121.94 207.58,119.55 206.00,119.32"/>
    </edge>
    <edge id=":n21_1" function="internal">
        <lane id=":n21_1_0" index="0" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="214.75,131.50 214.75,88.50"/>
        <lane id=":n21_1_1" index="1" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="218.25,131.50 218.25,88.50"/>
    </edge>
    <edge id=":n21_3" function="internal">
        <lane id=":n21_3_0" index="0" disallow="pedestrian" speed="11.11" length="7.11" width="3.50" shape="218.25,131.50 219.11,124.44"/>
    </edge>
    <edge id=":n21_18" function="internal">
        <lane id=":n21_18_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="206.00,119.32 202.00,118.75"/>
    </edge>
    <edge id=":n21_19" function="internal">
        <lane id=":n21_19_0" index="0" disallow="pedestrian" speed="11.11" length="27.61" width="3.50" shape="219.11,124.44 219.48,121.33 223.19,114.06 229.36,109.70 238.00,108.25"/>
    </edge>
    <edge id=":n21_4" function="internal">
        <lane id=":n21_4_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="238.00,118.75 232.42,119.55 228.44,121.94 226.05,125.92 225.82,127.50"/>
    </edge>
    <edge id=":n21_5" function="internal">
        <lane id=":n21_5_0" index="0" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="238.00,118.75 202.00,118.75"/>
        <lane id=":n21_5_1" index="1" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="238.00,115.25 202.00,115.25"/>
        <lane id=":n21_5_2" index="2" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="238.00,111.75 202.00,111.75"/>
    </edge>
    <edge id=":n21_8" function="internal">
        <lane id=":n21_8_0" index="0" disallow="pedestrian" speed="11.11" length="5.20" width="3.50" shape="238.00,111.75 232.87,110.89"/>
    </edge>
    <edge id=":n21_20" function="internal">
        <lane id=":n21_20_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="225.82,127.50 225.25,131.50"/>
    </edge>
    <edge id=":n21_21" function="internal">
        <lane id=":n21_21_0" index="0" disallow="pedestrian" speed="11.11" length="29.52" width="3.50" shape="232.87,110.89 229.36,110.30 223.19,105.94 219.48,98.67 218.25,88.50"/>
    </edge>
    <edge id=":n21_9" function="internal">
        <lane id=":n21_9_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="225.25,88.50 226.05,94.08 228.44,98.06 232.42,100.45 234.00,100.68"/>
    </edge>
    <edge id=":n21_10" function="internal">
        <lane id=":n21_10_0" index="0" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="225.25,88.50 225.25,131.50"/>
        <lane id=":n21_10_1" index="1" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="221.75,88.50 221.75,131.50"/>
    </edge>
    <edge id=":n21_12" function="internal">
        <lane id=":n21_12_0" index="0" disallow="pedestrian" speed="11.11" length="7.11" width="3.50" shape="221.75,88.50 220.89,95.56"/>
    </edge>
    <edge id=":n21_22" function="internal">
        <lane id=":n21_22_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="234.00,100.68 238.00,101.25"/>
    </edge>
    <edge id=":n21_23" function="internal">
        <lane id=":n21_23_0" index="0" disallow="pedestrian" speed="11.11" length="27.61" width="3.50" shape="220.89,95.56 220.52,98.67 216.81,105.94 210.64,110.30 202.00,111.75"/>
    </edge>
    <edge id=":n21_13" function="internal">
        <lane id=":n21_13_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="202.00,101.25 207.58,100.45 211.56,98.06 213.95,94.08 214.18,92.50"/>
    </edge>
    <edge id=":n21_14" function="internal">
        <lane id=":n21_14_0" index="0" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="202.00,101.25 238.00,101.25"/>
        <lane id=":n21_14_1" index="1" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="202.00,104.75 238.00,104.75"/>
        <lane id=":n21_14_2" index="2" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="202.00,108.25 238.00,108.25"/>
    </edge>
    <edge id=":n21_17" function="internal">
        <lane id=":n21_17_0" index="0" disallow="pedestrian" speed="11.11" length="5.20" width="3.50" shape="202.00,108.25 207.13,109.11"/>
    </edge>
    <edge id=":n21_24" function="internal">
        <lane id=":n21_24_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="214.18,92.50 214.75,88.50"/>
    </edge>
    <edge id=":n21_25" function="internal">
        <lane id=":n21_25_0" index="0" disallow="pedestrian" speed="11.11" length="29.52" width="3.50" shape="207.13,109.11 210.64,109.70 216.81,114.06 220.52,121.33 221.75,131.50"/>
    </edge>
    <edge id=":n21_c0" function="crossing" crossingEdges="n21_n22 n22_n21">
        <lane id=":n21_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="227.00,129.50 213.00,129.50" outlineShape="227.10,131.50 212.90,131.50 212.69,128.14 212.48,127.50 227.52,127.50 227.31,128.14"/>
    </edge>
    <edge id=":n21_c1" function="crossing" crossingEdges="n21_n31 n31_n21">
        <lane id=":n21_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="236.00,99.50 236.00,120.50" outlineShape="238.00,99.40 238.00,120.60 234.64,120.81 234.00,121.02 234.00,98.98 234.64,99.19"/>
    </edge>
    <edge id=":n21_c2" function="crossing" crossingEdges="n21_n20 n20_n21">
        <lane id=":n21_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="213.00,90.50 227.00,90.50" outlineShape="212.90,88.50 227.10,88.50 227.31,91.86 227.52,92.50 212.48,92.50 212.69,91.86"/>
    </edge>
    <edge id=":n21_c3" function="crossing" crossingEdges="n21_n11 n11_n21">
        <lane id=":n21_c3_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="204.00,120.50 204.00,99.50" outlineShape="202.00,120.60 202.00,99.40 205.36,99.19 206.00,98.98 206.00,121.02 205.36,120.81"/>
    </edge>
    <edge id=":n21_w0" function="walkingarea">
        <lane id=":n21_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="202.00,120.50 202.00,122.50 211.00,131.50 213.00,131.50 212.69,128.14 211.78,125.39 210.25,123.25 208.11,121.72 205.36,120.81"/>
    </edge>
    <edge id=":n21_w1" function="walkingarea">
        <lane id=":n21_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="227.00,131.50 229.00,131.50 238.00,122.50 238.00,120.50 234.64,120.81 231.89,121.72 229.75,123.25 228.22,125.39 227.31,128.14"/>
    </edge>
    <edge id=":n21_w2" function="walkingarea">
        <lane id=":n21_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="238.00,99.50 238.00,97.50 229.00,88.50 227.00,88.50 227.31,91.86 228.22,94.61 229.75,96.75 231.89,98.28 234.64,99.19"/>
    </edge>
    <edge id=":n21_w3" function="walkingarea">
        <lane id=":n21_w3_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="213.00,88.50 211.00,88.50 202.00,97.50 202.00,99.50 205.36,99.19 208.11,98.28 210.25,96.75 211.78,94.61 212.69,91.86"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="214.75,241.50 213.95,235.92 211.56,231.94 207.58,229.55 206.00,229.32"/>
    </edge>
    <edge id=":n22_1" function="internal">
        <lane id=":n22_1_0" index="0" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="214.75,241.50 214.75,198.50"/>
        <lane id=":n22_1_1" index="1" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="218.25,241.50 218.25,198.50"/>
    </edge>
    <edge id=":n22_3" function="internal">
        <lane id=":n22_3_0" index="0" disallow="pedestrian" speed="11.11" length="7.11" width="3.50" shape="218.25,241.50 219.11,234.44"/>
    </edge>
    <edge id=":n22_18" function="internal">
        <lane id=":n22_18_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="206.00,229.32 202.00,228.75"/>
    </edge>
    <edge id=":n22_19" function="internal">
        <lane id=":n22_19_0" index="0" disallow="pedestrian" speed="11.11" length="27.61" width="3.50" shape="219.11,234.44 219.48,231.33 223.19,224.06 229.36,219.70 238.00,218.25"/>
    </edge>
    <edge id=":n22_4" function="internal">
        <lane id=":n22_4_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="238.00,228.75 232.42,229.55 228.44,231.94 226.05,235.92 225.82,237.50"/>
    </edge>
    <edge id=":n22_5" function="internal">
        <lane id=":n22_5_0" index="0" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="238.00,228.75 202.00,228.75"/>
        <lane id=":n22_5_1" index="1" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="238.00,225.25 202.00,225.25"/>
        <lane id=":n22_5_2" index="2" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="238.00,221.75 202.00,221.75"/>
    </edge>
    <edge id=":n22_8" function="internal">
        <lane id=":n22_8_0" index="0" disallow="pedestrian" speed="11.11" length="5.20" width="3.50" shape="238.00,221.75 232.87,220.89"/>
    </edge>
    <edge id=":n22_20" function="internal">
        <lane id=":n22_20_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="225.82,237.50 225.25,241.50"/>
    </edge>
    <edge id=":n22_21" function="internal">
        <lane id=":n22_21_0" index="0" disallow="pedestrian" speed="11.11" length="29.52" width="3.50" shape="232.87,220.89 229.36,220.30 223.19,215.94 219.48,208.67 218.25,198.50"/>
    </edge>
    <edge id=":n22_9" function="internal">
        <lane id=":n22_9_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="225.25,198.50 226.05,204.08 228.44,208.06 232.42,210.45 234.00,210.68"/>
    </edge>
    <edge id=":n22_10" function="internal">
        <lane id=":n22_10_0" index="0" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="225.25,198.50 225.25,241.50"/>
        <lane id=":n22_10_1" index="1" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="221.75,198.50 221.75,241.50"/>
    </edge>
    <edge id=":n22_12" function="internal">
        <lane id=":n22_12_0" index="0" disallow="pedestrian" speed="11.11" length="7.11" width="3.50" shape="221.75,198.50 220.89,205.56"/>
    </edge>
    <edge id=":n22_22" function="internal">
        <lane id=":n22_22_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="234.00,210.68 238.00,211.25"/>
    </edge>
    <edge id=":n22_23" function="internal">
        <lane id=":n22_23_0" index="0" disallow="pedestrian" speed="11.11" length="27.61" width="3.50" shape="220.89,205.56 220.52,208.67 216.81,215.94 210.64,220.30 202.00,221.75"/>
    </edge>
    <edge id=":n22_13" function="internal">
        <lane id=":n22_13_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="202.00,211.25 207.58,210.45 211.56,208.06 213.95,204.08 214.18,202.50"/>
    </edge>
    <edge id=":n22_14" function="internal">
        <lane id=":n22_14_0" index="0" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="202.00,211.25 238.00,211.25"/>
        <lane id=":n22_14_1" index="1" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="202.00,214.75 238.00,214.75"/>
        <lane id=":n22_14_2" index="2" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="202.00,218.25 238.00,218.25"/>
    </edge>
    <edge id=":n22_17" function="internal">
        <lane id=":n22_17_0" index="0" disallow="pedestrian" speed="11.11" length="5.20" width="3.50" shape="202.00,218.25 207.13,219.11"/>
    </edge>
    <edge id=":n22_24" function="internal">
        <lane id=":n22_24_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="214.18,202.50 214.75,198.50"/>
    </edge>
    <edge id=":n22_25" function="internal">
        <lane id=":n22_25_0" index="0" disallow="pedestrian" speed="11.11" length="29.52" width="3.50" shape="207.13,219.11 210.64,219.70 216.81,224.06 220.52,231.33 221.75,241.50"/>
    </edge>
    <edge id=":n22_c0" function="crossing" crossingEdges="n22_n23 n23_n22">
        <lane id=":n22_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="227.00,239.50 213.00,239.50" outlineShape="227.10,241.50 212.90,241.50 212.69,238.14 212.48,237.50 227.52,237.50 227.31,238.14"/>
    </edge>
    <edge id=":n22_c1" function="crossing" crossingEdges="n22_n32 n32_n22">
        <lane id=":n22_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="236.00,209.50 236.00,230.50" outlineShape="238.00,209.40 238.00,230.60 234.64,230.81 234.00,231.02 234.00,208.98 234.64,209.19"/>
    </edge>
    <edge id=":n22_c2" function="crossing" crossingEdges="n22_n21 n21_n22">
        <lane id=":n22_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="213.00,200.50 227.00,200.50" outlineShape="212.90,198.50 227.10,198.50 227.31,201.86 227.52,202.50 212.48,202.50 212.69,201.86"/>
    </edge>
    <edge id=":n22_c3" function="crossing" crossingEdges="n22_bn bn_n22">
        <lane id=":n22_c3_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="204.00,230.50 204.00,209.50" outlineShape="202.00,230.60 202.00,209.40 205.36,209.19 206.00,208.98 206.00,231.02 205.36,230.81"/>
    </edge>
    <edge id=":n22_w0" function="walkingarea">
        <lane id=":n22_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="202.00,230.50 202.00,232.50 211.00,241.50 213.00,241.50 212.69,238.14 211.78,235.39 210.25,233.25 208.11,231.72 205.36,230.81"/>
    </edge>
    <edge id=":n22_w1" function="walkingarea">
        <lane id=":n22_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="227.00,241.50 229.00,241.50 238.00,232.50 238.00,230.50 234.64,230.81 231.89,231.72 229.75,233.25 228.22,235.39 227.31,238.14"/>
    </edge>
    <edge id=":n22_w2" function="walkingarea">
        <lane id=":n22_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="238.00,209.50 238.00,207.50 229.00,198.50 227.00,198.50 227.31,201.86 228.22,204.61 229.75,206.75 231.89,208.28 234.64,209.19"/>
    </edge>
    <edge id=":n22_w3" function="walkingarea">
        <lane id=":n22_w3_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="213.00,198.50 211.00,198.50 202.00,207.50 202.00,209.50 205.36,209.19 208.11,208.28 210.25,206.75 211.78,204.61 212.69,201.86"/>
    </edge>
    <edge id=":n23_0" function="internal">
        <lane id=":n23_0_0" index="0" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="238.00,335.25 202.00,335.25"/>
        <lane id=":n23_0_1" index="1" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="238.00,331.75 202.00,331.75"/>
    </edge>
    <edge id=":n23_2" function="internal">
        <lane id=":n23_2_0" index="0" disallow="pedestrian" speed="11.11" length="6.07" width="3.50" shape="238.00,331.75 231.99,330.89"/>
    </edge>
    <edge id=":n23_8" function="internal">
        <lane id=":n23_8_0" index="0" disallow="pedestrian" speed="11.11" length="25.78" width="3.50" shape="231.99,330.89 229.36,330.52 223.19,326.81 219.48,320.64 218.25,312.00"/>
    </edge>
    <edge id=":n23_3" function="internal">
        <lane id=":n23_3_0" index="0" disallow="pedestrian" speed="9.55" length="20.56" width="3.50" shape="225.25,312.00 226.05,317.58 228.44,321.56 232.42,323.95 238.00,324.75"/>
    </edge>
    <edge id=":n23_4" function="internal">
        <lane id=":n23_4_0" index="0" disallow="pedestrian" speed="11.11" length="31.85" width="3.50" shape="221.75,312.00 220.52,320.64 216.81,326.81 210.64,330.52 202.00,331.75"/>
    </edge>
    <edge id=":n23_5" function="internal">
        <lane id=":n23_5_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="202.00,324.75 207.58,323.95 211.56,321.56 213.95,317.58 214.18,316.00"/>
    </edge>
    <edge id=":n23_6" function="internal">
        <lane id=":n23_6_0" index="0" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="202.00,324.75 238.00,324.75"/>
        <lane id=":n23_6_1" index="1" disallow="pedestrian" speed="11.11" length="36.00" width="3.50" shape="202.00,328.25 238.00,328.25"/>
    </edge>
    <edge id=":n23_9" function="internal">
        <lane id=":n23_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="214.18,316.00 214.75,312.00"/>
    </edge>
    <edge id=":n23_c0" function="crossing" crossingEdges="n23_n33 n33_n23">
        <lane id=":n23_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="236.00,323.00 236.00,337.00" outlineShape="238.00,323.00 238.00,337.00 234.00,337.00 234.00,322.48 234.64,322.69"/>
    </edge>
    <edge id=":n23_c1" function="crossing" crossingEdges="n23_n22 n22_n23">
        <lane id=":n23_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="213.00,314.00 227.00,314.00" outlineShape="212.90,312.00 227.10,312.00 227.31,315.36 227.52,316.00 212.48,316.00 212.69,315.36"/>
    </edge>
    <edge id=":n23_c2" function="crossing" crossingEdges="n23_n13 n13_n23">
        <lane id=":n23_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="204.00,337.00 204.00,323.00" outlineShape="202.00,337.00 202.00,323.00 205.36,322.69 206.00,322.48 206.00,337.00"/>
    </edge>
    <edge id=":n23_w0" function="walkingarea">
        <lane id=":n23_w0_0" index="0" allow="pedestrian" speed="2.78" length="23.42" width="4.00" shape="206.00,337.00 202.00,337.00 202.00,339.00 238.00,339.00 238.00,337.00 234.00,337.00"/>
    </edge>
    <edge id=":n23_w1" function="walkingarea">
        <lane id=":n23_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="238.00,323.00 238.00,321.00 229.00,312.00 227.00,312.00 227.31,315.36 228.22,318.11 229.75,320.25 231.89,321.78 234.64,322.69"/>
    </edge>
    <edge id=":n23_w2" function="walkingarea">
        <lane id=":n23_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="213.00,312.00 211.00,312.00 202.00,321.00 202.00,323.00 205.36,322.69 208.11,321.78 210.25,320.25 211.78,318.11 212.69,315.36"/>
    </edge>
    <edge id=":n30.n20_0" function="internal">
        <lane id=":n30.n20_0_0" index="0" disallow="pedestrian" speed="8.65" length="0.54" width="3.50" shape="315.93,5.27 315.82,5.26 315.74,5.25 315.67,5.25 315.56,5.25"/>
        <lane id=":n30.n20_0_1" index="1" disallow="pedestrian" speed="8.65" length="0.54" width="3.50" shape="316.27,1.79 316.06,1.76 315.91,1.75 315.77,1.75 315.56,1.75"/>
    </edge>
    <edge id=":n30.n20_2" function="internal">
        <lane id=":n30.n20_2_0" index="0" disallow="pedestrian" speed="8.65" length="1.23" width="3.50" shape="315.56,-5.25 315.97,-5.25 316.26,-5.24 316.54,-5.22 316.96,-5.18"/>
        <lane id=":n30.n20_2_1" index="1" disallow="pedestrian" speed="8.65" length="1.23" width="3.50" shape="315.56,-1.75 315.87,-1.75 316.09,-1.74 316.30,-1.73 316.61,-1.70"/>
    </edge>
    <edge id=":n30.n20_c0" function="crossing" crossingEdges="n30.n20.n31 n30.n31.n20">
        <lane id=":n30.n20_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="315.14,-7.12 313.76,6.81" outlineShape="317.13,-6.92 315.75,7.01 315.56,8.61 315.56,9.00 315.74,7.11 311.77,6.62 313.15,-7.32 315.56,-9.00 315.56,-7.00 315.89,-7.00 316.14,-7.00 316.34,-6.99 316.55,-6.98 316.80,-6.96"/>
    </edge>
    <edge id=":n30.n20_w0" function="walkingarea">
        <lane id=":n30.n20_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="315.56,7.00 315.56,9.00 315.75,7.01 315.71,7.01 315.68,7.00 315.65,7.00 315.63,7.00 315.60,7.00"/>
    </edge>
    <edge id=":n30.n20_w1" function="walkingarea">
        <lane id=":n30.n20_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.63" width="4.00" shape="317.13,-6.92 317.33,-8.91 316.95,-8.95 316.67,-8.97 316.44,-8.99 316.21,-9.00 315.93,-9.00 315.56,-9.00 315.56,-7.00 315.89,-7.00 316.14,-7.00 316.34,-6.99 316.55,-6.98 316.80,-6.96"/>
    </edge>
    <edge id=":n30.n31_0" function="internal">
        <lane id=":n30.n31_0_0" index="0" disallow="pedestrian" speed="8.65" length="0.54" width="3.50" shape="324.75,14.44 324.75,14.33 324.75,14.26 324.74,14.18 324.73,14.07"/>
        <lane id=":n30.n31_0_1" index="1" disallow="pedestrian" speed="8.65" length="0.54" width="3.50" shape="328.25,14.44 328.25,14.23 328.25,14.09 328.24,13.94 328.21,13.73"/>
    </edge>
    <edge id=":n30.n31_2" function="internal">
        <lane id=":n30.n31_2_0" index="0" disallow="pedestrian" speed="8.65" length="1.23" width="3.50" shape="335.18,13.04 335.22,13.46 335.24,13.74 335.25,14.03 335.25,14.44"/>
        <lane id=":n30.n31_2_1" index="1" disallow="pedestrian" speed="8.65" length="1.23" width="3.50" shape="331.70,13.39 331.73,13.70 331.74,13.91 331.75,14.13 331.75,14.44"/>
    </edge>
    <edge id=":n30.n31_c0" function="crossing" crossingEdges="n30_n31 n31_n30">
        <lane id=":n30.n31_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="337.00,12.44 323.00,12.44" outlineShape="337.00,14.44 323.00,14.44 321.39,14.41 321.00,14.44 323.00,14.44 323.00,10.44 337.00,10.44 338.91,12.67 336.92,12.87 336.96,13.20 336.98,13.45 336.99,13.66 337.00,13.86 337.00,14.11"/>
    </edge>
    <edge id=":n30.n31_w0" function="walkingarea">
        <lane id=":n30.n31_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="322.99,14.25 321.00,14.44 323.00,14.44 323.00,14.40 323.00,14.37 323.00,14.35 323.00,14.32 322.99,14.29"/>
    </edge>
    <edge id=":n30.n31_w1" function="walkingarea">
        <lane id=":n30.n31_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.63" width="4.00" shape="337.00,14.44 339.00,14.44 339.00,14.07 339.00,13.79 338.99,13.56 338.97,13.33 338.95,13.05 338.91,12.67 336.92,12.87 336.96,13.20 336.98,13.45 336.99,13.66 337.00,13.86 337.00,14.11"/>
    </edge>
    <edge id=":n31_0" function="internal">
        <lane id=":n31_0_0" index="0" disallow="pedestrian" speed="9.55" length="20.56" width="3.50" shape="324.75,131.50 323.95,125.92 321.56,121.94 317.58,119.55 312.00,118.75"/>
        <lane id=":n31_0_1" index="1" disallow="pedestrian" speed="10.72" length="26.21" width="3.50" shape="328.25,131.50 327.23,124.39 324.19,119.31 319.11,116.27 312.00,115.25"/>
    </edge>
    <edge id=":n31_2" function="internal">
        <lane id=":n31_2_0" index="0" disallow="pedestrian" speed="11.11" length="43.07" width="3.50" shape="328.25,131.50 324.75,88.50"/>
        <lane id=":n31_2_1" index="1" disallow="pedestrian" speed="11.11" length="43.07" width="3.50" shape="328.25,131.50 328.25,88.50"/>
    </edge>
    <edge id=":n31_4" function="internal">
        <lane id=":n31_4_0" index="0" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="335.25,88.50 335.25,131.50"/>
        <lane id=":n31_4_1" index="1" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="331.75,88.50 331.75,131.50"/>
    </edge>
    <edge id=":n31_6" function="internal">
        <lane id=":n31_6_0" index="0" disallow="pedestrian" speed="11.11" length="37.66" width="3.50" shape="331.75,88.50 330.52,100.20 326.81,108.56 320.64,113.58 312.00,115.25"/>
        <lane id=":n31_6_1" index="1" disallow="pedestrian" speed="11.11" length="34.72" width="3.50" shape="331.75,88.50 330.52,98.67 326.81,105.94 320.64,110.30 312.00,111.75"/>
    </edge>
    <edge id=":n31_8" function="internal">
        <lane id=":n31_8_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="312.00,101.25 317.58,100.45 321.56,98.06 323.95,94.08 324.18,92.50"/>
        <lane id=":n31_8_1" index="1" disallow="pedestrian" speed="10.72" length="22.17" width="3.50" shape="312.00,104.75 319.11,103.73 324.19,100.69 327.23,95.61 327.68,92.50"/>
    </edge>
    <edge id=":n31_10" function="internal">
        <lane id=":n31_10_0" index="0" disallow="pedestrian" speed="11.11" length="34.72" width="3.50" shape="312.00,108.25 320.64,109.70 326.81,114.06 330.52,121.33 331.75,131.50"/>
    </edge>
    <edge id=":n31_11" function="internal">
        <lane id=":n31_11_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="324.18,92.50 324.75,88.50"/>
        <lane id=":n31_11_1" index="1" disallow="pedestrian" speed="10.72" length="4.04" width="3.50" shape="327.68,92.50 328.25,88.50"/>
    </edge>
    <edge id=":n31_c0" function="crossing" crossingEdges="n31_n32 n32_n31">
        <lane id=":n31_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="337.00,129.50 323.00,129.50" outlineShape="337.00,131.50 323.00,131.50 322.69,128.14 322.48,127.50 337.00,127.50"/>
    </edge>
    <edge id=":n31_c1" function="crossing" crossingEdges="n31_n30 n30_n31">
        <lane id=":n31_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="323.00,90.50 337.00,90.50" outlineShape="323.00,88.50 337.00,88.50 337.00,92.50 322.48,92.50 322.69,91.86"/>
    </edge>
    <edge id=":n31_c2" function="crossing" crossingEdges="n31_n21 n21_n31">
        <lane id=":n31_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="314.00,120.50 314.00,99.50" outlineShape="312.00,120.60 312.00,99.40 315.36,99.19 316.00,98.98 316.00,121.02 315.36,120.81"/>
    </edge>
    <edge id=":n31_w0" function="walkingarea">
        <lane id=":n31_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="312.00,120.50 312.00,122.50 321.00,131.50 323.00,131.50 322.69,128.14 321.78,125.39 320.25,123.25 318.11,121.72 315.36,120.81"/>
    </edge>
    <edge id=":n31_w1" function="walkingarea">
        <lane id=":n31_w1_0" index="0" allow="pedestrian" speed="2.78" length="28.08" width="4.00" shape="337.00,127.50 337.00,131.50 339.00,131.50 339.00,88.50 337.00,88.50 337.00,92.50"/>
    </edge>
    <edge id=":n31_w2" function="walkingarea">
        <lane id=":n31_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="323.00,88.50 321.00,88.50 312.00,97.50 312.00,99.50 315.36,99.19 318.11,98.28 320.25,96.75 321.78,94.61 322.69,91.86"/>
    </edge>
    <edge id=":n32_0" function="internal">
        <lane id=":n32_0_0" index="0" disallow="pedestrian" speed="9.55" length="20.56" width="3.50" shape="324.75,241.50 323.95,235.92 321.56,231.94 317.58,229.55 312.00,228.75"/>
        <lane id=":n32_0_1" index="1" disallow="pedestrian" speed="10.72" length="26.21" width="3.50" shape="328.25,241.50 327.23,234.39 324.19,229.31 319.11,226.27 312.00,225.25"/>
    </edge>
    <edge id=":n32_2" function="internal">
        <lane id=":n32_2_0" index="0" disallow="pedestrian" speed="11.11" length="43.07" width="3.50" shape="328.25,241.50 324.75,198.50"/>
        <lane id=":n32_2_1" index="1" disallow="pedestrian" speed="11.11" length="43.07" width="3.50" shape="328.25,241.50 328.25,198.50"/>
    </edge>
    <edge id=":n32_4" function="internal">
        <lane id=":n32_4_0" index="0" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="335.25,198.50 335.25,241.50"/>
        <lane id=":n32_4_1" index="1" disallow="pedestrian" speed="11.11" length="43.00" width="3.50" shape="331.75,198.50 331.75,241.50"/>
    </edge>
    <edge id=":n32_6" function="internal">
        <lane id=":n32_6_0" index="0" disallow="pedestrian" speed="11.11" length="37.66" width="3.50" shape="331.75,198.50 330.52,210.20 326.81,218.56 320.64,223.58 312.00,225.25"/>
        <lane id=":n32_6_1" index="1" disallow="pedestrian" speed="11.11" length="34.72" width="3.50" shape="331.75,198.50 330.52,208.67 326.81,215.94 320.64,220.30 312.00,221.75"/>
    </edge>
    <edge id=":n32_8" function="internal">
        <lane id=":n32_8_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="312.00,211.25 317.58,210.45 321.56,208.06 323.95,204.08 324.18,202.50"/>
        <lane id=":n32_8_1" index="1" disallow="pedestrian" speed="10.72" length="22.17" width="3.50" shape="312.00,214.75 319.11,213.73 324.19,210.69 327.23,205.61 327.68,202.50"/>
    </edge>
    <edge id=":n32_10" function="internal">
        <lane id=":n32_10_0" index="0" disallow="pedestrian" speed="11.11" length="34.72" width="3.50" shape="312.00,218.25 320.64,219.70 326.81,224.06 330.52,231.33 331.75,241.50"/>
    </edge>
    <edge id=":n32_11" function="internal">
        <lane id=":n32_11_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="324.18,202.50 324.75,198.50"/>
        <lane id=":n32_11_1" index="1" disallow="pedestrian" speed="10.72" length="4.04" width="3.50" shape="327.68,202.50 328.25,198.50"/>
    </edge>
    <edge id=":n32_c0" function="crossing" crossingEdges="n32_n33 n33_n32">
        <lane id=":n32_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="337.00,239.50 323.00,239.50" outlineShape="337.00,241.50 323.00,241.50 322.69,238.14 322.48,237.50 337.00,237.50"/>
    </edge>
    <edge id=":n32_c1" function="crossing" crossingEdges="n32_n31 n31_n32">
        <lane id=":n32_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="323.00,200.50 337.00,200.50" outlineShape="323.00,198.50 337.00,198.50 337.00,202.50 322.48,202.50 322.69,201.86"/>
    </edge>
    <edge id=":n32_c2" function="crossing" crossingEdges="n32_n22 n22_n32">
        <lane id=":n32_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="314.00,230.50 314.00,209.50" outlineShape="312.00,230.60 312.00,209.40 315.36,209.19 316.00,208.98 316.00,231.02 315.36,230.81"/>
    </edge>
    <edge id=":n32_w0" function="walkingarea">
        <lane id=":n32_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="312.00,230.50 312.00,232.50 321.00,241.50 323.00,241.50 322.69,238.14 321.78,235.39 320.25,233.25 318.11,231.72 315.36,230.81"/>
    </edge>
    <edge id=":n32_w1" function="walkingarea">
        <lane id=":n32_w1_0" index="0" allow="pedestrian" speed="2.78" length="28.08" width="4.00" shape="337.00,237.50 337.00,241.50 339.00,241.50 339.00,198.50 337.00,198.50 337.00,202.50"/>
    </edge>
    <edge id=":n32_w2" function="walkingarea">
        <lane id=":n32_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="323.00,198.50 321.00,198.50 312.00,207.50 312.00,209.50 315.36,209.19 318.11,208.28 320.25,206.75 321.78,204.61 322.69,201.86"/>
    </edge>
    <edge id=":n33.n23_0" function="internal">
        <lane id=":n33.n23_0_0" index="0" disallow="pedestrian" speed="8.65" length="1.23" width="3.50" shape="316.96,335.18 316.54,335.22 316.26,335.24 315.97,335.25 315.56,335.25"/>
        <lane id=":n33.n23_0_1" index="1" disallow="pedestrian" speed="8.65" length="1.23" width="3.50" shape="316.61,331.70 316.30,331.73 316.09,331.74 315.87,331.75 315.56,331.75"/>
    </edge>
    <edge id=":n33.n23_2" function="internal">
        <lane id=":n33.n23_2_0" index="0" disallow="pedestrian" speed="8.65" length="0.54" width="3.50" shape="315.56,324.75 315.67,324.75 315.74,324.75 315.82,324.74 315.93,324.73"/>
        <lane id=":n33.n23_2_1" index="1" disallow="pedestrian" speed="8.65" length="0.54" width="3.50" shape="315.56,328.25 315.77,328.25 315.91,328.25 316.06,328.24 316.27,328.21"/>
    </edge>
    <edge id=":n33.n23_c0" function="crossing" crossingEdges="n33.n23.n32 n33.n32.n23">
        <lane id=":n33.n23_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="313.76,323.19 315.14,337.12" outlineShape="315.75,322.99 317.13,336.92 315.56,339.00 315.93,339.00 316.21,339.00 316.44,338.99 316.67,338.97 316.95,338.95 317.33,338.91 317.14,337.02 313.15,337.32 311.77,323.38 315.56,321.39 315.56,323.00"/>
    </edge>
    <edge id=":n33.n23_w0" function="walkingarea">
        <lane id=":n33.n23_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.63" width="4.00" shape="315.56,337.00 315.56,339.00 315.93,339.00 316.21,339.00 316.44,338.99 316.67,338.97 316.95,338.95 317.33,338.91 317.13,336.92 316.80,336.96 316.55,336.98 316.34,336.99 316.14,337.00 315.89,337.00"/>
    </edge>
    <edge id=":n33.n23_w1" function="walkingarea">
        <lane id=":n33.n23_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="315.75,322.99 315.56,321.00 315.56,323.00 315.60,323.00 315.63,323.00 315.65,323.00 315.68,323.00 315.71,322.99"/>
    </edge>
    <edge id=":n33.n32_0" function="internal">
        <lane id=":n33.n32_0_0" index="0" disallow="pedestrian" speed="8.65" length="1.23" width="3.50" shape="335.25,315.56 335.25,315.97 335.24,316.26 335.22,316.54 335.18,316.96"/>
        <lane id=":n33.n32_0_1" index="1" disallow="pedestrian" speed="8.65" length="1.23" width="3.50" shape="331.75,315.56 331.75,315.87 331.74,316.09 331.73,316.30 331.70,316.61"/>
    </edge>
    <edge id=":n33.n32_2" function="internal">
        <lane id=":n33.n32_2_0" index="0" disallow="pedestrian" speed="8.65" length="0.54" width="3.50" shape="324.73,315.93 324.74,315.82 324.75,315.74 324.75,315.67 324.75,315.56"/>
        <lane id=":n33.n32_2_1" index="1" disallow="pedestrian" speed="8.65" length="0.54" width="3.50" shape="328.21,316.27 328.24,316.06 328.25,315.91 328.25,315.77 328.25,315.56"/>
    </edge>
    <edge id=":n33.n32_c0" function="crossing" crossingEdges="n33_n32 n32_n33">
        <lane id=":n33.n32_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="323.00,317.56 337.00,317.56" outlineShape="323.00,315.56 337.00,315.56 338.91,317.33 338.95,316.95 338.97,316.67 338.99,316.44 339.00,316.21 339.00,315.93 339.00,315.56 337.05,315.56 337.00,319.56 323.00,319.56 321.39,315.59 322.99,315.75"/>
    </edge>
    <edge id=":n33.n32_w0" function="walkingarea">
        <lane id=":n33.n32_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.63" width="4.00" shape="336.92,317.13 338.91,317.33 338.95,316.95 338.97,316.67 338.99,316.44 339.00,316.21 339.00,315.93 339.00,315.56 337.00,315.56 337.00,315.89 337.00,316.14 336.99,316.34 336.98,316.55 336.96,316.80"/>
    </edge>
    <edge id=":n33.n32_w1" function="walkingarea">
        <lane id=":n33.n32_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="323.00,315.56 321.00,315.56 322.99,315.75 322.99,315.71 323.00,315.68 323.00,315.65 323.00,315.63 323.00,315.60"/>
    </edge>

    <edge id="bn_bs" from="bn" to="bs" priority="1" shape="165.00,220.00 165.00,180.00,2.60 165.00,158.50,5.61 165.00,140.00,7.00 165.00,80.00,7.00 165.00,58.00,5.35 165.00,40.00,2.94 165.00,0.00">
        <lane id="bn_bs_0" index="0" disallow="pedestrian" speed="8.33" length="181.36" width="3.50" shape="163.25,198.50 163.25,180.00,2.60 163.25,158.50,5.61 163.25,140.00,7.00 163.25,80.00,7.00 163.25,58.00,5.35 163.25,40.00,2.94 163.25,18.00"/>
    </edge>
    <edge id="bn_n12" from="bn" to="n12" priority="3">
        <lane id="bn_n12_0" index="0" allow="pedestrian" speed="11.11" length="24.50" width="2.00" shape="152.50,231.50 128.00,231.50"/>
        <lane id="bn_n12_1" index="1" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="152.50,228.75 128.00,228.75"/>
        <lane id="bn_n12_2" index="2" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="152.50,225.25 128.00,225.25"/>
        <lane id="bn_n12_3" index="3" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="152.50,221.75 128.00,221.75"/>
    </edge>
    <edge id="bn_n22" from="bn" to="n22" priority="3">
        <lane id="bn_n22_0" index="0" allow="pedestrian" speed="11.11" length="24.50" width="2.00" shape="177.50,208.50 202.00,208.50"/>
        <lane id="bn_n22_1" index="1" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="177.50,211.25 202.00,211.25"/>
        <lane id="bn_n22_2" index="2" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="177.50,214.75 202.00,214.75"/>
        <lane id="bn_n22_3" index="3" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="177.50,218.25 202.00,218.25"/>
    </edge>
    <edge id="bs_bn" from="bs" to="bn" priority="1" shape="165.00,0.00 165.00,40.00,2.94 165.00,58.00,5.35 165.00,80.00,7.00 165.00,140.00,7.00 165.00,158.50,5.61 165.00,180.00,2.60 165.00,220.00">
        <lane id="bs_bn_0" index="0" disallow="pedestrian" speed="8.33" length="181.36" width="3.50" shape="166.75,18.00 166.75,40.00,2.94 166.75,58.00,5.35 166.75,80.00,7.00 166.75,140.00,7.00 166.75,158.50,5.61 166.75,180.00,2.60 166.75,198.50"/>
    </edge>
    <edge id="bs_n10" from="bs" to="n10" priority="3">
        <lane id="bs_n10_0" index="0" allow="pedestrian" speed="11.11" length="24.50" width="2.00" shape="152.50,8.00 128.00,8.00"/>
        <lane id="bs_n10_1" index="1" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="152.50,5.25 128.00,5.25"/>
        <lane id="bs_n10_2" index="2" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="152.50,1.75 128.00,1.75"/>
    </edge>
    <edge id="bs_n20" from="bs" to="n20" priority="3">
        <lane id="bs_n20_0" index="0" allow="pedestrian" speed="11.11" length="24.50" width="2.00" shape="177.50,-8.00 202.00,-8.00"/>
        <lane id="bs_n20_1" index="1" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="177.50,-5.25 202.00,-5.25"/>
        <lane id="bs_n20_2" index="2" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="177.50,-1.75 202.00,-1.75"/>
    </edge>
    <edge id="n00.n01.n10" from="n00.n01" to="n00.n10" priority="2" shape="0.00,14.00 0.27,11.27 1.07,8.64 2.36,6.22 4.10,4.10 6.22,2.36 8.64,1.07 11.27,0.27 14.00,0.00">
        <lane id="n00.n01.n10_0" index="0" allow="pedestrian" speed="6.20" length="27.96" width="2.00" shape="-7.92,12.77 -7.61,9.70 -6.36,5.57 -4.33,1.76 -1.58,-1.58 1.76,-4.33 5.57,-6.36 9.70,-7.61 12.77,-7.92"/>
        <lane id="n00.n01.n10_1" index="1" disallow="pedestrian" speed="6.20" length="27.96" width="3.50" shape="-5.18,13.04 -4.90,10.24 -3.80,6.62 -2.03,3.29 0.37,0.37 3.29,-2.03 6.62,-3.80 10.24,-4.90 13.04,-5.18"/>
        <lane id="n00.n01.n10_2" index="2" disallow="pedestrian" speed="6.20" length="27.96" width="3.50" shape="-1.70,13.39 -1.45,10.93 -0.55,7.97 0.90,5.24 2.86,2.86 5.24,0.90 7.97,-0.55 10.93,-1.45 13.39,-1.70"/>
    </edge>
    <edge id="n00.n10.n01" from="n00.n10" to="n00.n01" priority="3" shape="14.00,0.00 11.27,0.27 8.64,1.07 6.22,2.36 4.10,4.10 2.36,6.22 1.07,8.64 0.27,11.27 0.00,14.00">
        <lane id="n00.n10.n01_0" index="0" allow="pedestrian" speed="6.20" length="14.18" width="2.00" shape="14.35,8.00 12.84,8.15 11.71,8.50 10.68,9.05 9.78,9.78 9.05,10.68 8.50,11.71 8.15,12.84 8.00,14.35"/>
        <lane id="n00.n10.n01_1" index="1" disallow="pedestrian" speed="6.20" length="14.18" width="3.50" shape="14.07,5.27 12.30,5.44 10.66,5.94 9.15,6.75 7.83,7.83 6.75,9.15 5.94,10.66 5.44,12.30 5.27,14.07"/>
        <lane id="n00.n10.n01_2" index="2" disallow="pedestrian" speed="6.20" length="14.18" width="3.50" shape="13.73,1.79 11.61,1.99 9.31,2.69 7.20,3.82 5.34,5.34 3.82,7.20 2.69,9.31 1.99,11.61 1.79,13.73"/>
    </edge>
    <edge id="n00_n01" from="n00.n01" to="n01" priority="2">
        <lane id="n00_n01_0" index="0" allow="pedestrian" speed="11.11" length="74.06" width="2.00" shape="8.00,14.44 8.00,88.50"/>
        <lane id="n00_n01_1" index="1" disallow="pedestrian" speed="11.11" length="74.06" width="3.50" shape="5.25,14.44 5.25,88.50"/>
        <lane id="n00_n01_2" index="2" disallow="pedestrian" speed="11.11" length="74.06" width="3.50" shape="1.75,14.44 1.75,88.50"/>
    </edge>
    <edge id="n00_n10" from="n00.n10" to="n10" priority="3">
        <lane id="n00_n10_0" index="0" allow="pedestrian" speed="11.11" length="77.56" width="2.00" shape="14.44,-8.00 92.00,-8.00"/>
        <lane id="n00_n10_1" index="1" disallow="pedestrian" speed="11.11" length="77.56" width="3.50" shape="14.44,-5.25 92.00,-5.25"/>
        <lane id="n00_n10_2" index="2" disallow="pedestrian" speed="11.11" length="77.56" width="3.50" shape="14.44,-1.75 92.00,-1.75"/>
    </edge>
    <edge id="n01_n00" from="n01" to="n00.n01" priority="2">
        <lane id="n01_n00_0" index="0" allow="pedestrian" speed="11.11" length="74.06" width="2.00" shape="-8.00,88.50 -8.00,14.44"/>
        <lane id="n01_n00_1" index="1" disallow="pedestrian" speed="11.11" length="74.06" width="3.50" shape="-5.25,88.50 -5.25,14.44"/>
        <lane id="n01_n00_2" index="2" disallow="pedestrian" speed="11.11" length="74.06" width="3.50" shape="-1.75,88.50 -1.75,14.44"/>
    </edge>
    <edge id="n01_n02" from="n01" to="n02" priority="2">
        <lane id="n01_n02_0" index="0" allow="pedestrian" speed="11.11" length="67.00" width="2.00" shape="8.00,131.50 8.00,198.50"/>
        <lane id="n01_n02_1" index="1" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="5.25,131.50 5.25,198.50"/>
        <lane id="n01_n02_2" index="2" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="1.75,131.50 1.75,198.50"/>
    </edge>
    <edge id="n01_n11" from="n01" to="n11" priority="3">
        <lane id="n01_n11_0" index="0" allow="pedestrian" speed="11.11" length="74.00" width="2.00" shape="18.00,98.50 92.00,98.50"/>
        <lane id="n01_n11_1" index="1" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="18.00,101.25 92.00,101.25"/>
        <lane id="n01_n11_2" index="2" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="18.00,104.75 92.00,104.75"/>
        <lane id="n01_n11_3" index="3" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="18.00,108.25 92.00,108.25"/>
    </edge>
    <edge id="n02_n01" from="n02" to="n01" priority="2">
        <lane id="n02_n01_0" index="0" allow="pedestrian" speed="11.11" length="67.00" width="2.00" shape="-8.00,198.50 -8.00,131.50"/>
        <lane id="n02_n01_1" index="1" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="-5.25,198.50 -5.25,131.50"/>
        <lane id="n02_n01_2" index="2" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="-1.75,198.50 -1.75,131.50"/>
    </edge>
    <edge id="n02_n03" from="n02" to="n03.n02" priority="2">
        <lane id="n02_n03_0" index="0" allow="pedestrian" speed="11.11" length="74.06" width="2.00" shape="8.00,241.50 8.00,315.56"/>
        <lane id="n02_n03_1" index="1" disallow="pedestrian" speed="11.11" length="74.06" width="3.50" shape="5.25,241.50 5.25,315.56"/>
        <lane id="n02_n03_2" index="2" disallow="pedestrian" speed="11.11" length="74.06" width="3.50" shape="1.75,241.50 1.75,315.56"/>
    </edge>
    <edge id="n02_n12" from="n02" to="n12" priority="3">
        <lane id="n02_n12_0" index="0" allow="pedestrian" speed="11.11" length="74.00" width="2.00" shape="18.00,208.50 92.00,208.50"/>
        <lane id="n02_n12_1" index="1" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="18.00,211.25 92.00,211.25"/>
        <lane id="n02_n12_2" index="2" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="18.00,214.75 92.00,214.75"/>
        <lane id="n02_n12_3" index="3" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="18.00,218.25 92.00,218.25"/>
    </edge>
    <edge id="n03.n02.n13" from="n03.n02" to="n03.n13" priority="2" shape="0.00,316.00 0.27,318.73 1.07,321.36 2.36,323.78 4.10,325.90 6.22,327.64 8.64,328.93 11.27,329.73 14.00,330.00">
        <lane id="n03.n02.n13_0" index="0" allow="pedestrian" speed="6.20" length="14.18" width="2.00" shape="8.00,315.65 8.15,317.16 8.50,318.29 9.05,319.32 9.78,320.22 10.68,320.95 11.71,321.50 12.84,321.85 14.35,322.00"/>
        <lane id="n03.n02.n13_1" index="1" disallow="pedestrian" speed="6.20" length="14.18" width="3.50" shape="5.27,315.93 5.44,317.70 5.94,319.34 6.75,320.85 7.83,322.17 9.15,323.25 10.66,324.06 12.30,324.56 14.07,324.73"/>
        <lane id="n03.n02.n13_2" index="2" disallow="pedestrian" speed="6.20" length="14.18" width="3.50" shape="1.79,316.27 1.99,318.39 2.69,320.69 3.82,322.80 5.34,324.66 7.20,326.18 9.31,327.31 11.61,328.01 13.73,328.21"/>
    </edge>
    <edge id="n03.n13.n02" from="n03.n13" to="n03.n02" priority="3" shape="14.00,330.00 11.27,329.73 8.64,328.93 6.22,327.64 4.10,325.90 2.36,323.78 1.07,321.36 0.27,318.73 0.00,316.00">
        <lane id="n03.n13.n02_0" index="0" allow="pedestrian" speed="6.20" length="27.96" width="2.00" shape="12.77,337.92 9.70,337.61 5.57,336.36 1.76,334.33 -1.58,331.58 -4.33,328.24 -6.36,324.43 -7.61,320.30 -7.92,317.23"/>
        <lane id="n03.n13.n02_1" index="1" disallow="pedestrian" speed="6.20" length="27.96" width="3.50" shape="13.04,335.18 10.24,334.90 6.62,333.80 3.29,332.03 0.37,329.63 -2.03,326.71 -3.80,323.38 -4.90,319.76 -5.18,316.96"/>
        <lane id="n03.n13.n02_2" index="2" disallow="pedestrian" speed="6.20" length="27.96" width="3.50" shape="13.39,331.70 10.93,331.45 7.97,330.55 5.24,329.10 2.86,327.14 0.90,324.76 -0.55,322.03 -1.45,319.07 -1.70,316.61"/>
    </edge>
    <edge id="n03_n02" from="n03.n02" to="n02" priority="2">
        <lane id="n03_n02_0" index="0" allow="pedestrian" speed="11.11" length="74.06" width="2.00" shape="-8.00,315.56 -8.00,241.50"/>
        <lane id="n03_n02_1" index="1" disallow="pedestrian" speed="11.11" length="74.06" width="3.50" shape="-5.25,315.56 -5.25,241.50"/>
        <lane id="n03_n02_2" index="2" disallow="pedestrian" speed="11.11" length="74.06" width="3.50" shape="-1.75,315.56 -1.75,241.50"/>
    </edge>
    <edge id="n03_n13" from="n03.n13" to="n13" priority="3">
        <lane id="n03_n13_0" index="0" allow="pedestrian" speed="11.11" length="77.56" width="2.00" shape="14.44,322.00 92.00,322.00"/>
        <lane id="n03_n13_1" index="1" disallow="pedestrian" speed="11.11" length="77.56" width="3.50" shape="14.44,324.75 92.00,324.75"/>
        <lane id="n03_n13_2" index="2" disallow="pedestrian" speed="11.11" length="77.56" width="3.50" shape="14.44,328.25 92.00,328.25"/>
    </edge>
    <edge id="n10_bs" from="n10" to="bs" priority="3">
        <lane id="n10_bs_0" index="0" allow="pedestrian" speed="11.11" length="24.50" width="2.00" shape="128.00,-8.00 152.50,-8.00"/>
        <lane id="n10_bs_1" index="1" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="128.00,-5.25 152.50,-5.25"/>
        <lane id="n10_bs_2" index="2" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="128.00,-1.75 152.50,-1.75"/>
    </edge>
    <edge id="n10_n00" from="n10" to="n00.n10" priority="3">
        <lane id="n10_n00_0" index="0" allow="pedestrian" speed="11.11" length="77.56" width="2.00" shape="92.00,8.00 14.44,8.00"/>
        <lane id="n10_n00_1" index="1" disallow="pedestrian" speed="11.11" length="77.56" width="3.50" shape="92.00,5.25 14.44,5.25"/>
        <lane id="n10_n00_2" index="2" disallow="pedestrian" speed="11.11" length="77.56" width="3.50" shape="92.00,1.75 14.44,1.75"/>
    </edge>
    <edge id="n10_n11" from="n10" to="n11" priority="2">
        <lane id="n10_n11_0" index="0" allow="pedestrian" speed="11.11" length="70.50" width="2.00" shape="118.00,18.00 118.00,88.50"/>
        <lane id="n10_n11_1" index="1" disallow="pedestrian" speed="11.11" length="70.50" width="3.50" shape="115.25,18.00 115.25,88.50"/>
        <lane id="n10_n11_2" index="2" disallow="pedestrian" speed="11.11" length="70.50" width="3.50" shape="111.75,18.00 111.75,88.50"/>
    </edge>
    <edge id="n11_n01" from="n11" to="n01" priority="3">
        <lane id="n11_n01_0" index="0" allow="pedestrian" speed="11.11" length="74.00" width="2.00" shape="92.00,121.50 18.00,121.50"/>
        <lane id="n11_n01_1" index="1" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="92.00,118.75 18.00,118.75"/>
        <lane id="n11_n01_2" index="2" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="92.00,115.25 18.00,115.25"/>
        <lane id="n11_n01_3" index="3" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="92.00,111.75 18.00,111.75"/>
    </edge>
    <edge id="n11_n10" from="n11" to="n10" priority="2">
        <lane id="n11_n10_0" index="0" allow="pedestrian" speed="11.11" length="70.50" width="2.00" shape="102.00,88.50 102.00,18.00"/>
        <lane id="n11_n10_1" index="1" disallow="pedestrian" speed="11.11" length="70.50" width="3.50" shape="104.75,88.50 104.75,18.00"/>
        <lane id="n11_n10_2" index="2" disallow="pedestrian" speed="11.11" length="70.50" width="3.50" shape="108.25,88.50 108.25,18.00"/>
    </edge>
    <edge id="n11_n12" from="n11" to="n12" priority="2">
        <lane id="n11_n12_0" index="0" allow="pedestrian" speed="11.11" length="67.00" width="2.00" shape="118.00,131.50 118.00,198.50"/>
        <lane id="n11_n12_1" index="1" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="115.25,131.50 115.25,198.50"/>
        <lane id="n11_n12_2" index="2" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="111.75,131.50 111.75,198.50"/>
    </edge>
    <edge id="n11_n21" from="n11" to="n21" priority="3">
        <lane id="n11_n21_0" index="0" allow="pedestrian" speed="11.11" length="74.00" width="2.00" shape="128.00,98.50 202.00,98.50"/>
        <lane id="n11_n21_1" index="1" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="128.00,101.25 202.00,101.25"/>
        <lane id="n11_n21_2" index="2" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="128.00,104.75 202.00,104.75"/>
        <lane id="n11_n21_3" index="3" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="128.00,108.25 202.00,108.25"/>
    </edge>
    <edge id="n12_bn" from="n12" to="bn" priority="3">
        <lane id="n12_bn_0" index="0" allow="pedestrian" speed="11.11" length="24.50" width="2.00" shape="128.00,208.50 152.50,208.50"/>
        <lane id="n12_bn_1" index="1" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="128.00,211.25 152.50,211.25"/>
        <lane id="n12_bn_2" index="2" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="128.00,214.75 152.50,214.75"/>
        <lane id="n12_bn_3" index="3" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="128.00,218.25 152.50,218.25"/>
    </edge>
    <edge id="n12_n02" from="n12" to="n02" priority="3">
        <lane id="n12_n02_0" index="0" allow="pedestrian" speed="11.11" length="74.00" width="2.00" shape="92.00,231.50 18.00,231.50"/>
        <lane id="n12_n02_1" index="1" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="92.00,228.75 18.00,228.75"/>
        <lane id="n12_n02_2" index="2" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="92.00,225.25 18.00,225.25"/>
        <lane id="n12_n02_3" index="3" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="92.00,221.75 18.00,221.75"/>
    </edge>
    <edge id="n12_n11" from="n12" to="n11" priority="2">
        <lane id="n12_n11_0" index="0" allow="pedestrian" speed="11.11" length="67.00" width="2.00" shape="102.00,198.50 102.00,131.50"/>
        <lane id="n12_n11_1" index="1" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="104.75,198.50 104.75,131.50"/>
        <lane id="n12_n11_2" index="2" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="108.25,198.50 108.25,131.50"/>
    </edge>
    <edge id="n12_n13" from="n12" to="n13" priority="2">
        <lane id="n12_n13_0" index="0" allow="pedestrian" speed="11.11" length="70.50" width="2.00" shape="118.00,241.50 118.00,312.00"/>
        <lane id="n12_n13_1" index="1" disallow="pedestrian" speed="11.11" length="70.50" width="3.50" shape="115.25,241.50 115.25,312.00"/>
        <lane id="n12_n13_2" index="2" disallow="pedestrian" speed="11.11" length="70.50" width="3.50" shape="111.75,241.50 111.75,312.00"/>
    </edge>
    <edge id="n13_n03" from="n13" to="n03.n13" priority="3">
        <lane id="n13_n03_0" index="0" allow="pedestrian" speed="11.11" length="77.56" width="2.00" shape="92.00,338.00 14.44,338.00"/>
        <lane id="n13_n03_1" index="1" disallow="pedestrian" speed="11.11" length="77.56" width="3.50" shape="92.00,335.25 14.44,335.25"/>
        <lane id="n13_n03_2" index="2" disallow="pedestrian" speed="11.11" length="77.56" width="3.50" shape="92.00,331.75 14.44,331.75"/>
    </edge>
    <edge id="n13_n12" from="n13" to="n12" priority="2">
        <lane id="n13_n12_0" index="0" allow="pedestrian" speed="11.11" length="70.50" width="2.00" shape="102.00,312.00 102.00,241.50"/>
        <lane id="n13_n12_1" index="1" disallow="pedestrian" speed="11.11" length="70.50" width="3.50" shape="104.75,312.00 104.75,241.50"/>
        <lane id="n13_n12_2" index="2" disallow="pedestrian" speed="11.11" length="70.50" width="3.50" shape="108.25,312.00 108.25,241.50"/>
    </edge>
    <edge id="n13_n23" from="n13" to="n23" priority="3">
        <lane id="n13_n23_0" index="0" allow="pedestrian" speed="11.11" length="74.00" width="2.00" shape="128.00,322.00 202.00,322.00"/>
        <lane id="n13_n23_1" index="1" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="128.00,324.75 202.00,324.75"/>
        <lane id="n13_n23_2" index="2" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="128.00,328.25 202.00,328.25"/>
    </edge>
    <edge id="n20_bs" from="n20" to="bs" priority="3">
        <lane id="n20_bs_0" index="0" allow="pedestrian" speed="11.11" length="24.50" width="2.00" shape="202.00,8.00 177.50,8.00"/>
        <lane id="n20_bs_1" index="1" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="202.00,5.25 177.50,5.25"/>
        <lane id="n20_bs_2" index="2" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="202.00,1.75 177.50,1.75"/>
    </edge>
    <edge id="n20_n21" from="n20" to="n21" priority="2">
        <lane id="n20_n21_0" index="0" allow="pedestrian" speed="11.11" length="70.50" width="2.00" shape="228.00,18.00 228.00,88.50"/>
        <lane id="n20_n21_1" index="1" disallow="pedestrian" speed="11.11" length="70.50" width="3.50" shape="225.25,18.00 225.25,88.50"/>
        <lane id="n20_n21_2" index="2" disallow="pedestrian" speed="11.11" length="70.50" width="3.50" shape="221.75,18.00 221.75,88.50"/>
    </edge>
    <edge id="n20_n30" from="n20" to="n30.n20" priority="3">
        <lane id="n20_n30_0" index="0" allow="pedestrian" speed="11.11" length="77.56" width="2.00" shape="238.00,-8.00 315.56,-8.00"/>
        <lane id="n20_n30_1" index="1" disallow="pedestrian" speed="11.11" length="77.56" width="3.50" shape="238.00,-5.25 315.56,-5.25"/>
        <lane id="n20_n30_2" index="2" disallow="pedestrian" speed="11.11" length="77.56" width="3.50" shape="238.00,-1.75 315.56,-1.75"/>
    </edge>
    <edge id="n21_n11" from="n21" to="n11" priority="3">
        <lane id="n21_n11_0" index="0" allow="pedestrian" speed="11.11" length="74.00" width="2.00" shape="202.00,121.50 128.00,121.50"/>
        <lane id="n21_n11_1" index="1" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="202.00,118.75 128.00,118.75"/>
        <lane id="n21_n11_2" index="2" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="202.00,115.25 128.00,115.25"/>
        <lane id="n21_n11_3" index="3" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="202.00,111.75 128.00,111.75"/>
    </edge>
    <edge id="n21_n20" from="n21" to="n20" priority="2">
        <lane id="n21_n20_0" index="0" allow="pedestrian" speed="11.11" length="70.50" width="2.00" shape="212.00,88.50 212.00,18.00"/>
        <lane id="n21_n20_1" index="1" disallow="pedestrian" speed="11.11" length="70.50" width="3.50" shape="214.75,88.50 214.75,18.00"/>
        <lane id="n21_n20_2" index="2" disallow="pedestrian" speed="11.11" length="70.50" width="3.50" shape="218.25,88.50 218.25,18.00"/>
    </edge>
    <edge id="n21_n22" from="n21" to="n22" priority="2">
        <lane id="n21_n22_0" index="0" allow="pedestrian" speed="11.11" length="67.00" width="2.00" shape="228.00,131.50 228.00,198.50"/>
        <lane id="n21_n22_1" index="1" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="225.25,131.50 225.25,198.50"/>
        <lane id="n21_n22_2" index="2" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="221.75,131.50 221.75,198.50"/>
    </edge>
    <edge id="n21_n31" from="n21" to="n31" priority="3">
        <lane id="n21_n31_0" index="0" allow="pedestrian" speed="11.11" length="74.00" width="2.00" shape="238.00,98.50 312.00,98.50"/>
        <lane id="n21_n31_1" index="1" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="238.00,101.25 312.00,101.25"/>
        <lane id="n21_n31_2" index="2" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="238.00,104.75 312.00,104.75"/>
        <lane id="n21_n31_3" index="3" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="238.00,108.25 312.00,108.25"/>
    </edge>
    <edge id="n22_bn" from="n22" to="bn" priority="3">
        <lane id="n22_bn_0" index="0" allow="pedestrian" speed="11.11" length="24.50" width="2.00" shape="202.00,231.50 177.50,231.50"/>
        <lane id="n22_bn_1" index="1" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="202.00,228.75 177.50,228.75"/>
        <lane id="n22_bn_2" index="2" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="202.00,225.25 177.50,225.25"/>
        <lane id="n22_bn_3" index="3" disallow="pedestrian" speed="11.11" length="24.50" width="3.50" shape="202.00,221.75 177.50,221.75"/>
    </edge>
    <edge id="n22_n21" from="n22" to="n21" priority="2">
        <lane id="n22_n21_0" index="0" allow="pedestrian" speed="11.11" length="67.00" width="2.00" shape="212.00,198.50 212.00,131.50"/>
        <lane id="n22_n21_1" index="1" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="214.75,198.50 214.75,131.50"/>
        <lane id="n22_n21_2" index="2" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="218.25,198.50 218.25,131.50"/>
    </edge>
    <edge id="n22_n23" from="n22" to="n23" priority="2">
        <lane id="n22_n23_0" index="0" allow="pedestrian" speed="11.11" length="70.50" width="2.00" shape="228.00,241.50 228.00,312.00"/>
        <lane id="n22_n23_1" index="1" disallow="pedestrian" speed="11.11" length="70.50" width="3.50" shape="225.25,241.50 225.25,312.00"/>
        <lane id="n22_n23_2" index="2" disallow="pedestrian" speed="11.11" length="70.50" width="3.50" shape="221.75,241.50 221.75,312.00"/>
    </edge>
    <edge id="n22_n32" from="n22" to="n32" priority="3">
        <lane id="n22_n32_0" index="0" allow="pedestrian" speed="11.11" length="74.00" width="2.00" shape="238.00,208.50 312.00,208.50"/>
        <lane id="n22_n32_1" index="1" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="238.00,211.25 312.00,211.25"/>
        <lane id="n22_n32_2" index="2" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="238.00,214.75 312.00,214.75"/>
        <lane id="n22_n32_3" index="3" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="238.00,218.25 312.00,218.25"/>
    </edge>
    <edge id="n23_n13" from="n23" to="n13" priority="3">
        <lane id="n23_n13_0" index="0" allow="pedestrian" speed="11.11" length="74.00" width="2.00" shape="202.00,338.00 128.00,338.00"/>
        <lane id="n23_n13_1" index="1" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="202.00,335.25 128.00,335.25"/>
        <lane id="n23_n13_2" index="2" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="202.00,331.75 128.00,331.75"/>
    </edge>
    <edge id="n23_n22" from="n23" to="n22" priority="2">
        <lane id="n23_n22_0" index="0" allow="pedestrian" speed="11.11" length="70.50" width="2.00" shape="212.00,312.00 212.00,241.50"/>
        <lane id="n23_n22_1" index="1" disallow="pedestrian" speed="11.11" length="70.50" width="3.50" shape="214.75,312.00 214.75,241.50"/>
        <lane id="n23_n22_2" index="2" disallow="pedestrian" speed="11.11" length="70.50" width="3.50" shape="218.25,312.00 218.25,241.50"/>
    </edge>
    <edge id="n23_n33" from="n23" to="n33.n23" priority="3">
        <lane id="n23_n33_0" index="0" allow="pedestrian" speed="11.11" length="77.56" width="2.00" shape="238.00,322.00 315.56,322.00"/>
        <lane id="n23_n33_1" index="1" disallow="pedestrian" speed="11.11" length="77.56" width="3.50" shape="238.00,324.75 315.56,324.75"/>
        <lane id="n23_n33_2" index="2" disallow="pedestrian" speed="11.11" length="77.56" width="3.50" shape="238.00,328.25 315.56,328.25"/>
    </edge>
    <edge id="n30.n20.n31" from="n30.n20" to="n30.n31" priority="3" shape="316.00,0.00 318.73,0.27 321.36,1.07 323.78,2.36 325.90,4.10 327.64,6.22 328.93,8.64 329.73,11.27 330.00,14.00">
        <lane id="n30.n20.n31_0" index="0" allow="pedestrian" speed="6.20" length="27.96" width="2.00" shape="317.23,-7.92 320.30,-7.61 324.43,-6.36 328.24,-4.33 331.58,-1.58 334.33,1.76 336.36,5.57 337.61,9.70 337.92,12.77"/>
        <lane id="n30.n20.n31_1" index="1" disallow="pedestrian" speed="6.20" length="27.96" width="3.50" shape="316.96,-5.18 319.76,-4.90 323.38,-3.80 326.71,-2.03 329.63,0.37 332.03,3.29 333.80,6.62 334.90,10.24 335.18,13.04"/>
        <lane id="n30.n20.n31_2" index="2" disallow="pedestrian" speed="6.20" length="27.96" width="3.50" shape="316.61,-1.70 319.07,-1.45 322.03,-0.55 324.76,0.90 327.14,2.86 329.10,5.24 330.55,7.97 331.45,10.93 331.70,13.39"/>
    </edge>
    <edge id="n30.n31.n20" from="n30.n31" to="n30.n20" priority="2" shape="330.00,14.00 329.73,11.27 328.93,8.64 327.64,6.22 325.90,4.10 323.78,2.36 321.36,1.07 318.73,0.27 316.00,0.00">
        <lane id="n30.n31.n20_0" index="0" allow="pedestrian" speed="6.20" length="14.18" width="2.00" shape="322.00,14.35 321.85,12.84 321.50,11.71 320.95,10.68 320.22,9.78 319.32,9.05 318.29,8.50 317.16,8.15 315.65,8.00"/>
        <lane id="n30.n31.n20_1" index="1" disallow="pedestrian" speed="6.20" length="14.18" width="3.50" shape="324.73,14.07 324.56,12.30 324.06,10.66 323.25,9.15 322.17,7.83 320.85,6.75 319.34,5.94 317.70,5.44 315.93,5.27"/>
        <lane id="n30.n31.n20_2" index="2" disallow="pedestrian" speed="6.20" length="14.18" width="3.50" shape="328.21,13.73 328.01,11.61 327.31,9.31 326.18,7.20 324.66,5.34 322.80,3.82 320.69,2.69 318.39,1.99 316.27,1.79"/>
    </edge>
    <edge id="n30_n20" from="n30.n20" to="n20" priority="3">
        <lane id="n30_n20_0" index="0" allow="pedestrian" speed="11.11" length="77.56" width="2.00" shape="315.56,8.00 238.00,8.00"/>
        <lane id="n30_n20_1" index="1" disallow="pedestrian" speed="11.11" length="77.56" width="3.50" shape="315.56,5.25 238.00,5.25"/>
        <lane id="n30_n20_2" index="2" disallow="pedestrian" speed="11.11" length="77.56" width="3.50" shape="315.56,1.75 238.00,1.75"/>
    </edge>
    <edge id="n30_n31" from="n30.n31" to="n31" priority="2">
        <lane id="n30_n31_0" index="0" allow="pedestrian" speed="11.11" length="74.06" width="2.00" shape="338.00,14.44 338.00,88.50"/>
        <lane id="n30_n31_1" index="1" disallow="pedestrian" speed="11.11" length="74.06" width="3.50" shape="335.25,14.44 335.25,88.50"/>
        <lane id="n30_n31_2" index="2" disallow="pedestrian" speed="11.11" length="74.06" width="3.50" shape="331.75,14.44 331.75,88.50"/>
    </edge>
    <edge id="n31_n21" from="n31" to="n21" priority="3">
        <lane id="n31_n21_0" index="0" allow="pedestrian" speed="11.11" length="74.00" width="2.00" shape="312.00,121.50 238.00,121.50"/>
        <lane id="n31_n21_1" index="1" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="312.00,118.75 238.00,118.75"/>
        <lane id="n31_n21_2" index="2" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="312.00,115.25 238.00,115.25"/>
        <lane id="n31_n21_3" index="3" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="312.00,111.75 238.00,111.75"/>
    </edge>
    <edge id="n31_n30" from="n31" to="n30.n31" priority="2">
        <lane id="n31_n30_0" index="0" allow="pedestrian" speed="11.11" length="74.06" width="2.00" shape="322.00,88.50 322.00,14.44"/>
        <lane id="n31_n30_1" index="1" disallow="pedestrian" speed="11.11" length="74.06" width="3.50" shape="324.75,88.50 324.75,14.44"/>
        <lane id="n31_n30_2" index="2" disallow="pedestrian" speed="11.11" length="74.06" width="3.50" shape="328.25,88.50 328.25,14.44"/>
    </edge>
    <edge id="n31_n32" from="n31" to="n32" priority="2">
        <lane id="n31_n32_0" index="0" allow="pedestrian" speed="11.11" length="67.00" width="2.00" shape="338.00,131.50 338.00,198.50"/>
        <lane id="n31_n32_1" index="1" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="335.25,131.50 335.25,198.50"/>
        <lane id="n31_n32_2" index="2" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="331.75,131.50 331.75,198.50"/>
    </edge>
    <edge id="n32_n22" from="n32" to="n22" priority="3">
        <lane id="n32_n22_0" index="0" allow="pedestrian" speed="11.11" length="74.00" width="2.00" shape="312.00,231.50 238.00,231.50"/>
        <lane id="n32_n22_1" index="1" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="312.00,228.75 238.00,228.75"/>
        <lane id="n32_n22_2" index="2" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="312.00,225.25 238.00,225.25"/>
        <lane id="n32_n22_3" index="3" disallow="pedestrian" speed="11.11" length="74.00" width="3.50" shape="312.00,221.75 238.00,221.75"/>
    </edge>
    <edge id="n32_n31" from="n32" to="n31" priority="2">
        <lane id="n32_n31_0" index="0" allow="pedestrian" speed="11.11" length="67.00" width="2.00" shape="322.00,198.50 322.00,131.50"/>
        <lane id="n32_n31_1" index="1" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="324.75,198.50 324.75,131.50"/>
        <lane id="n32_n31_2" index="2" disallow="pedestrian" speed="11.11" length="67.00" width="3.50" shape="328.25,198.50 328.25,131.50"/>
    </edge>
    <edge id="n32_n33" from="n32" to="n33.n32" priority="2">
        <lane id="n32_n33_0" index="0" allow="pedestrian" speed="11.11" length="74.06" width="2.00" shape="338.00,241.50 338.00,315.56"/>
        <lane id="n32_n33_1" index="1" disallow="pedestrian" speed="11.11" length="74.06" width="3.50" shape="335.25,241.50 335.25,315.56"/>
        <lane id="n32_n33_2" index="2" disallow="pedestrian" speed="11.11" length="74.06" width="3.50" shape="331.75,241.50 331.75,315.56"/>
    </edge>
    <edge id="n33.n23.n32" from="n33.n23" to="n33.n32" priority="3" shape="316.00,330.00 318.73,329.73 321.36,328.93 323.78,327.64 325.90,325.90 327.64,323.78 328.93,321.36 329.73,318.73 330.00,316.00">
        <lane id="n33.n23.n32_0" index="0" allow="pedestrian" speed="6.20" length="14.18" width="2.00" shape="315.65,322.00 317.16,321.85 318.29,321.50 319.32,320.95 320.22,320.22 320.95,319.32 321.50,318.29 321.85,317.16 322.00,315.65"/>
        <lane id="n33.n23.n32_1" index="1" disallow="pedestrian" speed="6.20" length="14.18" width="3.50" shape="315.93,324.73 317.70,324.56 319.34,324.06 320.85,323.25 322.17,322.17 323.25,320.85 324.06,319.34 324.56,317.70 324.73,315.93"/>
        <lane id="n33.n23.n32_2" index="2" disallow="pedestrian" speed="6.20" length="14.18" width="3.50" shape="316.27,328.21 318.39,328.01 320.69,327.31 322.80,326.18 324.66,324.66 326.18,322.80 327.31,320.69 328.01,318.39 328.21,316.27"/>
    </edge>
    <edge id="n33.n32.n23" from="n33.n32" to="n33.n23" priority="2" shape="330.00,316.00 329.73,318.73 328.93,321.36 327.64,323.78 325.90,325.90 323.78,327.64 321.36,328.93 318.73,329.73 316.00,330.00">
        <lane id="n33.n32.n23_0" index="0" allow="pedestrian" speed="6.20" length="27.96" width="2.00" shape="337.92,317.23 337.61,320.30 336.36,324.43 334.33,328.24 331.58,331.58 328.24,334.33 324.43,336.36 320.30,337.61 317.23,337.92"/>
        <lane id="n33.n32.n23_1" index="1" disallow="pedestrian" speed="6.20" length="27.96" width="3.50" shape="335.18,316.96 334.90,319.76 333.80,323.38 332.03,326.71 329.63,329.63 326.71,332.03 323.38,333.80 319.76,334.90 316.96,335.18"/>
        <lane id="n33.n32.n23_2" index="2" disallow="pedestrian" speed="6.20" length="27.96" width="3.50" shape="331.70,316.61 331.45,319.07 330.55,322.03 329.10,324.76 327.14,327.14 324.76,329.10 322.03,330.55 319.07,331.45 316.61,331.70"/>
    </edge>
    <edge id="n33_n23" from="n33.n23" to="n23" priority="3">
        <lane id="n33_n23_0" index="0" allow="pedestrian" speed="11.11" length="77.56" width="2.00" shape="315.56,338.00 238.00,338.00"/>
        <lane id="n33_n23_1" index="1" disallow="pedestrian" speed="11.11" length="77.56" width="3.50" shape="315.56,335.25 238.00,335.25"/>
        <lane id="n33_n23_2" index="2" disallow="pedestrian" speed="11.11" length="77.56" width="3.50" shape="315.56,331.75 238.00,331.75"/>
    </edge>
    <edge id="n33_n32" from="n33.n32" to="n32" priority="2">
        <lane id="n33_n32_0" index="0" allow="pedestrian" speed="11.11" length="74.06" width="2.00" shape="322.00,315.56 322.00,241.50"/>
        <lane id="n33_n32_1" index="1" disallow="pedestrian" speed="11.11" length="74.06" width="3.50" shape="324.75,315.56 324.75,241.50"/>
        <lane id="n33_n32_2" index="2" disallow="pedestrian" speed="11.11" length="74.06" width="3.50" shape="328.25,315.56 328.25,241.50"/>
    </edge>

    <tlLogic id="n11" type="static" programID="0" offset="0">
        <phase duration="36" state="rrrrgGGGgrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGGgrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="gGGgrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="n12" type="static" programID="0" offset="0">
        <phase duration="36" state="rrrrgGGGgrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGGgrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="gGGgrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="n21" type="static" programID="0" offset="0">
        <phase duration="36" state="rrrrgGGGgrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGGgrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="gGGgrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="n22" type="static" programID="0" offset="0">
        <phase duration="36" state="rrrrgGGGgrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGGgrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="gGGgrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="bn" type="priority" x="165.00" y="220.00" incLanes="n22_bn_0 n22_bn_1 n22_bn_2 n22_bn_3 bs_bn_0 n12_bn_0 n12_bn_1 n12_bn_2 n12_bn_3 :bn_w1_0 :bn_w2_0 :bn_w0_0" intLanes=":bn_0_0 :bn_0_1 :bn_0_2 :bn_11_0 :bn_4_0 :bn_5_0 :bn_5_1 :bn_12_0 :bn_8_0 :bn_8_1 :bn_8_2 :bn_c0_0 :bn_c1_0 :bn_c2_0" shape="177.50,232.50 177.50,207.50 174.75,207.25 172.50,206.50 170.75,205.25 169.50,203.50 168.75,201.25 168.50,198.50 161.50,198.50 161.25,201.25 160.50,203.50 159.25,205.25 157.50,206.50 155.25,207.25 152.50,207.50 152.50,232.50" radius="9.00">
        <request index="0"  response="00000000000000" foes="10100001100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="10100001100000" cont="0"/>
        <request index="2"  response="00000000000000" foes="10100001100000" cont="0"/>
        <request index="3"  response="01011110000000" foes="01111111100000" cont="1"/>
        <request index="4"  response="00111100000000" foes="01111100000000" cont="0"/>
        <request index="5"  response="10011100001111" foes="11011100001111" cont="0"/>
        <request index="6"  response="10011100001111" foes="11011100001111" cont="0"/>
        <request index="7"  response="01000000000000" foes="11000000001000" cont="1"/>
        <request index="8"  response="00000000000000" foes="10100001111000" cont="0"/>
        <request index="9"  response="00000000000000" foes="10100001111000" cont="0"/>
        <request index="10" response="00000000000000" foes="10100001111000" cont="0"/>
        <request index="11" response="00011100001111" foes="00011100011111" cont="0"/>
        <request index="12" response="00000001110000" foes="00000011111000" cont="0"/>
        <request index="13" response="00011110000111" foes="00011111100111" cont="0"/>
    </junction>
    <junction id="bs" type="priority" x="165.00" y="0.00" incLanes="bn_bs_0 n20_bs_0 n20_bs_1 n20_bs_2 n10_bs_0 n10_bs_1 n10_bs_2 :bs_w0_0 :bs_w1_0 :bs_w2_0" intLanes=":bs_0_0 :bs_1_0 :bs_8_0 :bs_3_0 :bs_3_1 :bs_5_0 :bs_5_1 :bs_9_0 :bs_c0_0 :bs_c1_0 :bs_c2_0" shape="161.50,18.00 168.50,18.00 168.75,15.25 169.50,13.00 170.75,11.25 172.50,10.00 174.75,9.25 177.50,9.00 177.50,-9.00 152.50,-9.00 152.50,9.00 155.25,9.25 157.50,10.00 159.25,11.25 160.50,13.00 161.25,15.25" radius="9.00">
        <request index="0"  response="10000011000" foes="10100011000" cont="0"/>
        <request index="1"  response="01011111000" foes="01111111000" cont="0"/>
        <request index="2"  response="00100000000" foes="01110000000" cont="1"/>
        <request index="3"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="4"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="5"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="6"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="7"  response="00100011100" foes="10100011110" cont="1"/>
        <request index="8"  response="00000000011" foes="00010000111" cont="0"/>
        <request index="9"  response="00001111100" foes="00001111110" cont="0"/>
        <request index="10" response="00011111000" foes="00011111001" cont="0"/>
    </junction>
    <junction id="n00.n01" type="priority" x="0.00" y="14.00" incLanes="n01_n00_0 n01_n00_1 n01_n00_2 n00.n10.n01_0 n00.n10.n01_1 n00.n10.n01_2 :n00.n01_w1_0" intLanes=":n00.n01_0_0 :n00.n01_0_1 :n00.n01_2_0 :n00.n01_2_1 :n00.n01_c0_0" shape="-9.00,14.44 9.00,14.44 -8.91,12.67 -8.97,13.33 -8.99,13.56 -9.00,13.79 -9.00,14.07" radius="9.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="n00.n10" type="priority" x="14.00" y="0.00" incLanes="n10_n00_0 n10_n00_1 n10_n00_2 n00.n01.n10_0 n00.n01.n10_1 n00.n01.n10_2 :n00.n10_w1_0" intLanes=":n00.n10_0_0 :n00.n10_0_1 :n00.n10_2_0 :n00.n10_2_1 :n00.n10_c0_0" shape="14.44,9.00 14.44,-9.00 13.79,-9.00 13.56,-8.99 13.33,-8.97 13.05,-8.95 12.67,-8.91" radius="9.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="n01" type="priority" x="0.00" y="110.00" incLanes="n02_n01_0 n02_n01_1 n02_n01_2 n11_n01_0 n11_n01_1 n11_n01_2 n11_n01_3 n00_n01_0 n00_n01_1 n00_n01_2 :n01_w1_0 :n01_w2_0 :n01_w0_0" intLanes=":n01_0_0 :n01_0_1 :n01_2_0 :n01_2_1 :n01_11_0 :n01_11_1 :n01_6_0 :n01_7_0 :n01_7_1 :n01_9_0 :n01_9_1 :n01_c0_0 :n01_c1_0 :n01_c2_0" shape="-9.00,131.50 9.00,131.50 9.25,128.75 10.00,126.50 11.25,124.75 13.00,123.50 15.25,122.75 18.00,122.50 18.00,97.50 15.25,97.25 13.00,96.50 11.25,95.25 10.00,93.50 9.25,91.25 9.00,88.50 -9.00,88.50" radius="9.00">
        <request index="0"  response="00000001000000" foes="10100001000000" cont="0"/>
        <request index="1"  response="00000001000000" foes="10100001000000" cont="0"/>
        <request index="2"  response="01011111000000" foes="01111111000000" cont="0"/>
        <request index="3"  response="01011111000000" foes="01111111000000" cont="0"/>
        <request index="4"  response="00100000000000" foes="01111000000000" cont="1"/>
        <request index="5"  response="00100000000000" foes="01111000000000" cont="1"/>
        <request index="6"  response="10000000000000" foes="11011000001111" cont="0"/>
        <request index="7"  response="01000000000000" foes="11000000001100" cont="0"/>
        <request index="8"  response="01000000000000" foes="11000000001100" cont="0"/>
        <request index="9"  response="00000001110000" foes="10100001111100" cont="0"/>
        <request index="10" response="00000001110000" foes="10100001111100" cont="0"/>
        <request index="11" response="00011000001111" foes="00011000111111" cont="0"/>
        <request index="12" response="00000001110000" foes="00000111111100" cont="0"/>
        <request index="13" response="00011110000011" foes="00011111000011" cont="0"/>
    </junction>
    <junction id="n02" type="priority" x="0.00" y="220.00" incLanes="n03_n02_0 n03_n02_1 n03_n02_2 n12_n02_0 n12_n02_1 n12_n02_2 n12_n02_3 n01_n02_0 n01_n02_1 n01_n02_2 :n02_w1_0 :n02_w2_0 :n02_w0_0" intLanes=":n02_0_0 :n02_0_1 :n02_2_0 :n02_2_1 :n02_11_0 :n02_11_1 :n02_6_0 :n02_7_0 :n02_7_1 :n02_9_0 :n02_9_1 :n02_c0_0 :n02_c1_0 :n02_c2_0" shape="-9.00,241.50 9.00,241.50 9.25,238.75 10.00,236.50 11.25,234.75 13.00,233.50 15.25,232.75 18.00,232.50 18.00,207.50 15.25,207.25 13.00,206.50 11.25,205.25 10.00,203.50 9.25,201.25 9.00,198.50 -9.00,198.50" radius="9.00">
        <request index="0"  response="00000001000000" foes="10100001000000" cont="0"/>
        <request index="1"  response="00000001000000" foes="10100001000000" cont="0"/>
        <request index="2"  response="01011111000000" foes="01111111000000" cont="0"/>
        <request index="3"  response="01011111000000" foes="01111111000000" cont="0"/>
        <request index="4"  response="00100000000000" foes="01111000000000" cont="1"/>
        <request index="5"  response="00100000000000" foes="01111000000000" cont="1"/>
        <request index="6"  response="10000000000000" foes="11011000001111" cont="0"/>
        <request index="7"  response="01000000000000" foes="11000000001100" cont="0"/>
        <request index="8"  response="01000000000000" foes="11000000001100" cont="0"/>
        <request index="9"  response="00000001110000" foes="10100001111100" cont="0"/>
        <request index="10" response="00000001110000" foes="10100001111100" cont="0"/>
        <request index="11" response="00011000001111" foes="00011000111111" cont="0"/>
        <request index="12" response="00000001110000" foes="00000111111100" cont="0"/>
        <request index="13" response="00011110000011" foes="00011111000011" cont="0"/>
    </junction>
    <junction id="n03.n02" type="priority" x="0.00" y="316.00" incLanes="n03.n13.n02_0 n03.n13.n02_1 n03.n13.n02_2 n02_n03_0 n02_n03_1 n02_n03_2 :n03.n02_w1_0" intLanes=":n03.n02_0_0 :n03.n02_0_1 :n03.n02_2_0 :n03.n02_2_1 :n03.n02_c0_0" shape="-8.91,317.33 9.00,315.56 -9.00,315.56 -9.00,316.21 -8.99,316.44 -8.97,316.67 -8.95,316.95" radius="9.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="n03.n13" type="priority" x="14.00" y="330.00" incLanes="n13_n03_0 n13_n03_1 n13_n03_2 n03.n02.n13_0 n03.n02.n13_1 n03.n02.n13_2 :n03.n13_w1_0" intLanes=":n03.n13_0_0 :n03.n13_0_1 :n03.n13_2_0 :n03.n13_2_1 :n03.n13_c0_0" shape="14.44,339.00 14.44,321.00 12.67,338.91 13.33,338.97 13.56,338.99 13.79,339.00 14.07,339.00" radius="9.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="n10" type="priority" x="110.00" y="0.00" incLanes="n11_n10_0 n11_n10_1 n11_n10_2 bs_n10_0 bs_n10_1 bs_n10_2 n00_n10_0 n00_n10_1 n00_n10_2 :n10_w1_0 :n10_w2_0 :n10_w0_0" intLanes=":n10_0_0 :n10_1_0 :n10_8_0 :n10_3_0 :n10_3_1 :n10_5_0 :n10_5_1 :n10_9_0 :n10_c0_0 :n10_c1_0 :n10_c2_0" shape="101.00,18.00 119.00,18.00 119.25,15.25 120.00,13.00 121.25,11.25 123.00,10.00 125.25,9.25 128.00,9.00 128.00,-9.00 92.00,-9.00 92.00,9.00 94.75,9.25 97.00,10.00 98.75,11.25 100.00,13.00 100.75,15.25" radius="9.00">
        <request index="0"  response="10000011000" foes="10100011000" cont="0"/>
        <request index="1"  response="01011111000" foes="01111111000" cont="0"/>
        <request index="2"  response="00100000000" foes="01100000000" cont="1"/>
        <request index="3"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="4"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="5"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="6"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="7"  response="00100011000" foes="10100011010" cont="1"/>
        <request index="8"  response="00000000011" foes="00010000111" cont="0"/>
        <request index="9"  response="00001111100" foes="00001111110" cont="0"/>
        <request index="10" response="00011111000" foes="00011111001" cont="0"/>
    </junction>
    <junction id="n11" type="traffic_light" x="110.00" y="110.00" incLanes="n12_n11_0 n12_n11_1 n12_n11_2 n21_n11_0 n21_n11_1 n21_n11_2 n21_n11_3 n10_n11_0 n10_n11_1 n10_n11_2 n01_n11_0 n01_n11_1 n01_n11_2 n01_n11_3 :n11_w1_0 :n11_w2_0 :n11_w3_0 :n11_w0_0" intLanes=":n11_18_0 :n11_1_0 :n11_1_1 :n11_19_0 :n11_20_0 :n11_5_0 :n11_5_1 :n11_5_2 :n11_21_0 :n11_22_0 :n11_10_0 :n11_10_1 :n11_23_0 :n11_24_0 :n11_14_0 :n11_14_1 :n11_14_2 :n11_25_0 :n11_c0_0 :n11_c1_0 :n11_c2_0 :n11_c3_0" shape="101.00,131.50 119.00,131.50 119.25,128.75 120.00,126.50 121.25,124.75 123.00,123.50 125.25,122.75 128.00,122.50 128.00,97.50 125.25,97.25 123.00,96.50 121.25,95.25 120.00,93.50 119.25,91.25 119.00,88.50 101.00,88.50 100.75,91.25 100.00,93.50 98.75,95.25 97.00,96.50 94.75,97.25 92.00,97.50 92.00,122.50 94.75,122.75 97.00,123.50 98.75,124.75 100.00,126.50 100.75,128.75" radius="9.00">
        <request index="0"  response="1001000000000011100000" foes="1001000000000011100000" cont="1"/>
        <request index="1"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="2"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="3"  response="0011111100110111100000" foes="0011111100110111100000" cont="1"/>
        <request index="4"  response="0011000000000000000000" foes="0011000000110000000000" cont="1"/>
        <request index="5"  response="1010000000000000001001" foes="1010100001110000001111" cont="0"/>
        <request index="6"  response="1010000000000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="7"  response="1010000001000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="8"  response="0110011101000000001000" foes="0110011101110000001110" cont="1"/>
        <request index="9"  response="0110011100000000000000" foes="0110011100000000000000" cont="1"/>
        <request index="10" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="11" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="12" response="1100111100000111100110" foes="1100111100000111100110" cont="1"/>
        <request index="13" response="1100000000000000000000" foes="1100000000000000000110" cont="1"/>
        <request index="14" response="1010000001001000000000" foes="1010000001111100001110" cont="0"/>
        <request index="15" response="1010000001000000000000" foes="1010000001111100001110" cont="0"/>
        <request index="16" response="1010000001000000001000" foes="1010000001111100001110" cont="0"/>
        <request index="17" response="1001000001000011101000" foes="1001000001110011101110" cont="1"/>
        <request index="18" response="0000000000000000000000" foes="0000100000110000011111" cont="0"/>
        <request index="19" response="0000000000000000000000" foes="0000011100001111111000" cont="0"/>
        <request index="20" response="0000000000000000000000" foes="0000000011111100000110" cont="0"/>
        <request index="21" response="0000000000000000000000" foes="0000111111000011100001" cont="0"/>
    </junction>
    <junction id="n12" type="traffic_light" x="110.00" y="220.00" incLanes="n13_n12_0 n13_n12_1 n13_n12_2 bn_n12_0 bn_n12_1 bn_n12_2 bn_n12_3 n11_n12_0 n11_n12_1 n11_n12_2 n02_n12_0 n02_n12_1 n02_n12_2 n02_n12_3 :n12_w1_0 :n12_w2_0 :n12_w3_0 :n12_w0_0" intLanes=":n12_18_0 :n12_1_0 :n12_1_1 :n12_19_0 :n12_20_0 :n12_5_0 :n12_5_1 :n12_5_2 :n12_21_0 :n12_22_0 :n12_10_0 :n12_10_1 :n12_23_0 :n12_24_0 :n12_14_0 :n12_14_1 :n12_14_2 :n12_25_0 :n12_c0_0 :n12_c1_0 :n12_c2_0 :n12_c3_0" shape="101.00,241.50 119.00,241.50 119.25,238.75 120.00,236.50 121.25,234.75 123.00,233.50 125.25,232.75 128.00,232.50 128.00,207.50 125.25,207.25 123.00,206.50 121.25,205.25 120.00,203.50 119.25,201.25 119.00,198.50 101.00,198.50 100.75,201.25 100.00,203.50 98.75,205.25 97.00,206.50 94.75,207.25 92.00,207.50 92.00,232.50 94.75,232.75 97.00,233.50 98.75,234.75 100.00,236.50 100.75,238.75" radius="9.00">
        <request index="0"  response="1001000000000011100000" foes="1001000000000011100000" cont="1"/>
        <request index="1"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="2"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="3"  response="0011111100110111100000" foes="0011111100110111100000" cont="1"/>
        <request index="4"  response="0011000000000000000000" foes="0011000000110000000000" cont="1"/>
        <request index="5"  response="1010000000000000001001" foes="1010100001110000001111" cont="0"/>
        <request index="6"  response="1010000000000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="7"  response="1010000001000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="8"  response="0110011101000000001000" foes="0110011101110000001110" cont="1"/>
        <request index="9"  response="0110011100000000000000" foes="0110011100000000000000" cont="1"/>
        <request index="10" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="11" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="12" response="1100111100000111100110" foes="1100111100000111100110" cont="1"/>
        <request index="13" response="1100000000000000000000" foes="1100000000000000000110" cont="1"/>
        <request index="14" response="1010000001001000000000" foes="1010000001111100001110" cont="0"/>
        <request index="15" response="1010000001000000000000" foes="1010000001111100001110" cont="0"/>
        <request index="16" response="1010000001000000001000" foes="1010000001111100001110" cont="0"/>
        <request index="17" response="1001000001000011101000" foes="1001000001110011101110" cont="1"/>
        <request index="18" response="0000000000000000000000" foes="0000100000110000011111" cont="0"/>
        <request index="19" response="0000000000000000000000" foes="0000011100001111111000" cont="0"/>
        <request index="20" response="0000000000000000000000" foes="0000000011111100000110" cont="0"/>
        <request index="21" response="0000000000000000000000" foes="0000111111000011100001" cont="0"/>
    </junction>
    <junction id="n13" type="priority" x="110.00" y="330.00" incLanes="n23_n13_0 n23_n13_1 n23_n13_2 n12_n13_0 n12_n13_1 n12_n13_2 n03_n13_0 n03_n13_1 n03_n13_2 :n13_w1_0 :n13_w2_0 :n13_w0_0" intLanes=":n13_0_0 :n13_0_1 :n13_8_0 :n13_3_0 :n13_4_0 :n13_9_0 :n13_6_0 :n13_6_1 :n13_c0_0 :n13_c1_0 :n13_c2_0" shape="128.00,339.00 128.00,321.00 125.25,320.75 123.00,320.00 121.25,318.75 120.00,317.00 119.25,314.75 119.00,312.00 101.00,312.00 100.75,314.75 100.00,317.00 98.75,318.75 97.00,320.00 94.75,320.75 92.00,321.00 92.00,339.00" radius="9.00">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011000000" foes="01111010000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="n20" type="priority" x="220.00" y="0.00" incLanes="n21_n20_0 n21_n20_1 n21_n20_2 n30_n20_0 n30_n20_1 n30_n20_2 bs_n20_0 bs_n20_1 bs_n20_2 :n20_w1_0 :n20_w2_0 :n20_w0_0" intLanes=":n20_0_0 :n20_1_0 :n20_8_0 :n20_3_0 :n20_3_1 :n20_5_0 :n20_5_1 :n20_9_0 :n20_c0_0 :n20_c1_0 :n20_c2_0" shape="211.00,18.00 229.00,18.00 229.25,15.25 230.00,13.00 231.25,11.25 233.00,10.00 235.25,9.25 238.00,9.00 238.00,-9.00 202.00,-9.00 202.00,9.00 204.75,9.25 207.00,10.00 208.75,11.25 210.00,13.00 210.75,15.25" radius="9.00">
        <request index="0"  response="10000011000" foes="10100011000" cont="0"/>
        <request index="1"  response="01011111000" foes="01111111000" cont="0"/>
        <request index="2"  response="00100000000" foes="01100000000" cont="1"/>
        <request index="3"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="4"  response="00000000000" foes="11010000011" cont="0"/>
        <request index="5"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="6"  response="00000000000" foes="11000000010" cont="0"/>
        <request index="7"  response="00100011000" foes="10100011010" cont="1"/>
        <request index="8"  response="00000000011" foes="00010000111" cont="0"/>
        <request index="9"  response="00001111100" foes="00001111110" cont="0"/>
        <request index="10" response="00011111000" foes="00011111001" cont="0"/>
    </junction>
    <junction id="n21" type="traffic_light" x="220.00" y="110.00" incLanes="n22_n21_0 n22_n21_1 n22_n21_2 n31_n21_0 n31_n21_1 n31_n21_2 n31_n21_3 n20_n21_0 n20_n21_1 n20_n21_2 n11_n21_0 n11_n21_1 n11_n21_2 n11_n21_3 :n21_w1_0 :n21_w2_0 :n21_w3_0 :n21_w0_0" intLanes=":n21_18_0 :n21_1_0 :n21_1_1 :n21_19_0 :n21_20_0 :n21_5_0 :n21_5_1 :n21_5_2 :n21_21_0 :n21_22_0 :n21_10_0 :n21_10_1 :n21_23_0 :n21_24_0 :n21_14_0 :n21_14_1 :n21_14_2 :n21_25_0 :n21_c0_0 :n21_c1_0 :n21_c2_0 :n21_c3_0" shape="211.00,131.50 229.00,131.50 229.25,128.75 230.00,126.50 231.25,124.75 233.00,123.50 235.25,122.75 238.00,122.50 238.00,97.50 235.25,97.25 233.00,96.50 231.25,95.25 230.00,93.50 229.25,91.25 229.00,88.50 211.00,88.50 210.75,91.25 210.00,93.50 208.75,95.25 207.00,96.50 204.75,97.25 202.00,97.50 202.00,122.50 204.75,122.75 207.00,123.50 208.75,124.75 210.00,126.50 210.75,128.75" radius="9.00">
        <request index="0"  response="1001000000000011100000" foes="1001000000000011100000" cont="1"/>
        <request index="1"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="2"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="3"  response="0011111100110111100000" foes="0011111100110111100000" cont="1"/>
        <request index="4"  response="0011000000000000000000" foes="0011000000110000000000" cont="1"/>
        <request index="5"  response="1010000000000000001001" foes="1010100001110000001111" cont="0"/>
        <request index="6"  response="1010000000000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="7"  response="1010000001000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="8"  response="0110011101000000001000" foes="0110011101110000001110" cont="1"/>
        <request index="9"  response="0110011100000000000000" foes="0110011100000000000000" cont="1"/>
        <request index="10" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="11" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="12" response="1100111100000111100110" foes="1100111100000111100110" cont="1"/>
        <request index="13" response="1100000000000000000000" foes="1100000000000000000110" cont="1"/>
        <request index="14" response="1010000001001000000000" foes="1010000001111100001110" cont="0"/>
        <request index="15" response="1010000001000000000000" foes="1010000001111100001110" cont="0"/>
        <request index="16" response="1010000001000000001000" foes="1010000001111100001110" cont="0"/>
        <request index="17" response="1001000001000011101000" foes="1001000001110011101110" cont="1"/>
        <request index="18" response="0000000000000000000000" foes="0000100000110000011111" cont="0"/>
        <request index="19" response="0000000000000000000000" foes="0000011100001111111000" cont="0"/>
        <request index="20" response="0000000000000000000000" foes="0000000011111100000110" cont="0"/>
        <request index="21" response="0000000000000000000000" foes="0000111111000011100001" cont="0"/>
    </junction>
    <junction id="n22" type="traffic_light" x="220.00" y="220.00" incLanes="n23_n22_0 n23_n22_1 n23_n22_2 n32_n22_0 n32_n22_1 n32_n22_2 n32_n22_3 n21_n22_0 n21_n22_1 n21_n22_2 bn_n22_0 bn_n22_1 bn_n22_2 bn_n22_3 :n22_w1_0 :n22_w2_0 :n22_w3_0 :n22_w0_0" intLanes=":n22_18_0 :n22_1_0 :n22_1_1 :n22_19_0 :n22_20_0 :n22_5_0 :n22_5_1 :n22_5_2 :n22_21_0 :n22_22_0 :n22_10_0 :n22_10_1 :n22_23_0 :n22_24_0 :n22_14_0 :n22_14_1 :n22_14_2 :n22_25_0 :n22_c0_0 :n22_c1_0 :n22_c2_0 :n22_c3_0" shape="211.00,241.50 229.00,241.50 229.25,238.75 230.00,236.50 231.25,234.75 233.00,233.50 235.25,232.75 238.00,232.50 238.00,207.50 235.25,207.25 233.00,206.50 231.25,205.25 230.00,203.50 229.25,201.25 229.00,198.50 211.00,198.50 210.75,201.25 210.00,203.50 208.75,205.25 207.00,206.50 204.75,207.25 202.00,207.50 202.00,232.50 204.75,232.75 207.00,233.50 208.75,234.75 210.00,236.50 210.75,238.75" radius="9.00">
        <request index="0"  response="1001000000000011100000" foes="1001000000000011100000" cont="1"/>
        <request index="1"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="2"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="3"  response="0011111100110111100000" foes="0011111100110111100000" cont="1"/>
        <request index="4"  response="0011000000000000000000" foes="0011000000110000000000" cont="1"/>
        <request index="5"  response="1010000000000000001001" foes="1010100001110000001111" cont="0"/>
        <request index="6"  response="1010000000000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="7"  response="1010000001000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="8"  response="0110011101000000001000" foes="0110011101110000001110" cont="1"/>
        <request index="9"  response="0110011100000000000000" foes="0110011100000000000000" cont="1"/>
        <request index="10" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="11" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="12" response="1100111100000111100110" foes="1100111100000111100110" cont="1"/>
        <request index="13" response="1100000000000000000000" foes="1100000000000000000110" cont="1"/>
        <request index="14" response="1010000001001000000000" foes="1010000001111100001110" cont="0"/>
        <request index="15" response="1010000001000000000000" foes="1010000001111100001110" cont="0"/>
        <request index="16" response="1010000001000000001000" foes="1010000001111100001110" cont="0"/>
        <request index="17" response="1001000001000011101000" foes="1001000001110011101110" cont="1"/>
        <request index="18" response="0000000000000000000000" foes="0000100000110000011111" cont="0"/>
        <request index="19" response="0000000000000000000000" foes="0000011100001111111000" cont="0"/>
        <request index="20" response="0000000000000000000000" foes="0000000011111100000110" cont="0"/>
        <request index="21" response="0000000000000000000000" foes="0000111111000011100001" cont="0"/>
    </junction>
    <junction id="n23" type="priority" x="220.00" y="330.00" incLanes="n33_n23_0 n33_n23_1 n33_n23_2 n22_n23_0 n22_n23_1 n22_n23_2 n13_n23_0 n13_n23_1 n13_n23_2 :n23_w1_0 :n23_w2_0 :n23_w0_0" intLanes=":n23_0_0 :n23_0_1 :n23_8_0 :n23_3_0 :n23_4_0 :n23_9_0 :n23_6_0 :n23_6_1 :n23_c0_0 :n23_c1_0 :n23_c2_0" shape="238.00,339.00 238.00,321.00 235.25,320.75 233.00,320.00 231.25,318.75 230.00,317.00 229.25,314.75 229.00,312.00 211.00,312.00 210.75,314.75 210.00,317.00 208.75,318.75 207.00,320.00 204.75,320.75 202.00,321.00 202.00,339.00" radius="9.00">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011000000" foes="01111010000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="n30.n20" type="priority" x="316.00" y="0.00" incLanes="n30.n31.n20_0 n30.n31.n20_1 n30.n31.n20_2 n20_n30_0 n20_n30_1 n20_n30_2 :n30.n20_w1_0" intLanes=":n30.n20_0_0 :n30.n20_0_1 :n30.n20_2_0 :n30.n20_2_1 :n30.n20_c0_0" shape="315.56,9.00 317.33,-8.91 316.67,-8.97 316.44,-8.99 316.21,-9.00 315.93,-9.00 315.56,-9.00" radius="9.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="n30.n31" type="priority" x="330.00" y="14.00" incLanes="n31_n30_0 n31_n30_1 n31_n30_2 n30.n20.n31_0 n30.n20.n31_1 n30.n20.n31_2 :n30.n31_w1_0" intLanes=":n30.n31_0_0 :n30.n31_0_1 :n30.n31_2_0 :n30.n31_2_1 :n30.n31_c0_0" shape="321.00,14.44 339.00,14.44 339.00,13.79 338.99,13.56 338.97,13.33 338.95,13.05 338.91,12.67" radius="9.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="n31" type="priority" x="330.00" y="110.00" incLanes="n32_n31_0 n32_n31_1 n32_n31_2 n30_n31_0 n30_n31_1 n30_n31_2 n21_n31_0 n21_n31_1 n21_n31_2 n21_n31_3 :n31_w1_0 :n31_w2_0 :n31_w0_0" intLanes=":n31_0_0 :n31_0_1 :n31_2_0 :n31_2_1 :n31_4_0 :n31_4_1 :n31_6_0 :n31_6_1 :n31_11_0 :n31_11_1 :n31_10_0 :n31_c0_0 :n31_c1_0 :n31_c2_0" shape="321.00,131.50 339.00,131.50 339.00,88.50 321.00,88.50 320.75,91.25 320.00,93.50 318.75,95.25 317.00,96.50 314.75,97.25 312.00,97.50 312.00,122.50 314.75,122.75 317.00,123.50 318.75,124.75 320.00,126.50 320.75,128.75" radius="9.00">
        <request index="0"  response="10000000000000" foes="10100011000000" cont="0"/>
        <request index="1"  response="10000000000000" foes="10100011000000" cont="0"/>
        <request index="2"  response="00011100000000" foes="01111111000000" cont="0"/>
        <request index="3"  response="00011100000000" foes="01111111000000" cont="0"/>
        <request index="4"  response="00010000000000" foes="01110000000000" cont="0"/>
        <request index="5"  response="00010000000000" foes="01110000000000" cont="0"/>
        <request index="6"  response="10010000001111" foes="11010000001111" cont="0"/>
        <request index="7"  response="10010000001111" foes="11010000001111" cont="0"/>
        <request index="8"  response="01000000000000" foes="11000000001100" cont="1"/>
        <request index="9"  response="01000000000000" foes="11000000001100" cont="1"/>
        <request index="10" response="00100000000000" foes="10100011111100" cont="0"/>
        <request index="11" response="00000000111111" foes="00010000111111" cont="0"/>
        <request index="12" response="00000011111100" foes="00001111111100" cont="0"/>
        <request index="13" response="00011100000000" foes="00011111000011" cont="0"/>
    </junction>
    <junction id="n32" type="priority" x="330.00" y="220.00" incLanes="n33_n32_0 n33_n32_1 n33_n32_2 n31_n32_0 n31_n32_1 n31_n32_2 n22_n32_0 n22_n32_1 n22_n32_2 n22_n32_3 :n32_w1_0 :n32_w2_0 :n32_w0_0" intLanes=":n32_0_0 :n32_0_1 :n32_2_0 :n32_2_1 :n32_4_0 :n32_4_1 :n32_6_0 :n32_6_1 :n32_11_0 :n32_11_1 :n32_10_0 :n32_c0_0 :n32_c1_0 :n32_c2_0" shape="321.00,241.50 339.00,241.50 339.00,198.50 321.00,198.50 320.75,201.25 320.00,203.50 318.75,205.25 317.00,206.50 314.75,207.25 312.00,207.50 312.00,232.50 314.75,232.75 317.00,233.50 318.75,234.75 320.00,236.50 320.75,238.75" radius="9.00">
        <request index="0"  response="10000000000000" foes="10100011000000" cont="0"/>
        <request index="1"  response="10000000000000" foes="10100011000000" cont="0"/>
        <request index="2"  response="00011100000000" foes="01111111000000" cont="0"/>
        <request index="3"  response="00011100000000" foes="01111111000000" cont="0"/>
        <request index="4"  response="00010000000000" foes="01110000000000" cont="0"/>
        <request index="5"  response="00010000000000" foes="01110000000000" cont="0"/>
        <request index="6"  response="10010000001111" foes="11010000001111" cont="0"/>
        <request index="7"  response="10010000001111" foes="11010000001111" cont="0"/>
        <request index="8"  response="01000000000000" foes="11000000001100" cont="1"/>
        <request index="9"  response="01000000000000" foes="11000000001100" cont="1"/>
        <request index="10" response="00100000000000" foes="10100011111100" cont="0"/>
        <request index="11" response="00000000111111" foes="00010000111111" cont="0"/>
        <request index="12" response="00000011111100" foes="00001111111100" cont="0"/>
        <request index="13" response="00011100000000" foes="00011111000011" cont="0"/>
    </junction>
    <junction id="n33.n23" type="priority" x="316.00" y="330.00" incLanes="n33.n32.n23_0 n33.n32.n23_1 n33.n32.n23_2 n23_n33_0 n23_n33_1 n23_n33_2 :n33.n23_w1_0" intLanes=":n33.n23_0_0 :n33.n23_0_1 :n33.n23_2_0 :n33.n23_2_1 :n33.n23_c0_0" shape="317.33,338.91 315.56,321.00 315.56,339.00 316.21,339.00 316.44,338.99 316.67,338.97 316.95,338.95" radius="9.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="n33.n32" type="priority" x="330.00" y="316.00" incLanes="n32_n33_0 n32_n33_1 n32_n33_2 n33.n23.n32_0 n33.n23.n32_1 n33.n23.n32_2 :n33.n32_w1_0" intLanes=":n33.n32_0_0 :n33.n32_0_1 :n33.n32_2_0 :n33.n32_2_1 :n33.n32_c0_0" shape="339.00,315.56 321.00,315.56 338.91,317.33 338.97,316.67 338.99,316.44 339.00,316.21 339.00,315.93" radius="9.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>

    <junction id=":bn_11_0" type="internal" x="173.75" y="220.88" incLanes=":bn_3_0 n12_bn_1 n12_bn_2 n12_bn_3" intLanes=":bn_5_0 :bn_5_1 :bn_7_0 :bn_8_0 :bn_8_1 :bn_8_2 :bn_c0_0 :bn_c1_0"/>
    <junction id=":bn_12_0" type="internal" x="162.77" y="202.48" incLanes=":bn_7_0" intLanes=":bn_3_0 :bn_c1_0 :bn_c2_0"/>
    <junction id=":bs_8_0" type="internal" x="167.23" y="14.02" incLanes=":bs_2_0" intLanes=":bs_7_0 :bs_c0_0 :bs_c1_0"/>
    <junction id=":bs_9_0" type="internal" x="156.88" y="-0.88" incLanes=":bs_7_0 n20_bs_1 n20_bs_2" intLanes=":bs_1_0 :bs_2_0 :bs_3_0 :bs_3_1 :bs_c0_0 :bs_c2_0"/>
    <junction id=":n01_11_0" type="internal" x="5.82" y="127.50" incLanes=":n01_4_0" intLanes=":n01_9_0 :n01_9_1 :n01_c0_0 :n01_c1_0"/>
    <junction id=":n01_11_1" type="internal" x="2.32" y="127.50" incLanes=":n01_4_1" intLanes=":n01_9_0 :n01_9_1 :n01_c0_0 :n01_c1_0"/>
    <junction id=":n02_11_0" type="internal" x="5.82" y="237.50" incLanes=":n02_4_0" intLanes=":n02_9_0 :n02_9_1 :n02_c0_0 :n02_c1_0"/>
    <junction id=":n02_11_1" type="internal" x="2.32" y="237.50" incLanes=":n02_4_1" intLanes=":n02_9_0 :n02_9_1 :n02_c0_0 :n02_c1_0"/>
    <junction id=":n10_8_0" type="internal" x="115.82" y="14.00" incLanes=":n10_2_0" intLanes=":n10_c0_0 :n10_c1_0"/>
    <junction id=":n10_9_0" type="internal" x="98.01" y="-0.89" incLanes=":n10_7_0 bs_n10_1 bs_n10_2" intLanes=":n10_1_0 :n10_3_0 :n10_3_1 :n10_c0_0 :n10_c2_0"/>
    <junction id=":n11_18_0" type="internal" x="96.00" y="119.32" incLanes=":n11_0_0" intLanes=":n11_5_0 :n11_5_1 :n11_5_2 :n11_12_0 :n11_c0_0 :n11_c3_0"/>
    <junction id=":n11_19_0" type="internal" x="109.11" y="124.44" incLanes=":n11_3_0 n10_n11_1 n10_n11_2" intLanes=":n11_5_0 :n11_5_1 :n11_5_2 :n11_8_0 :n11_9_0 :n11_10_0 :n11_10_1 :n11_14_0 :n11_14_1 :n11_14_2 :n11_17_0 :n11_c0_0 :n11_c1_0"/>
    <junction id=":n11_20_0" type="internal" x="115.82" y="127.50" incLanes=":n11_4_0" intLanes=":n11_10_0 :n11_10_1 :n11_17_0 :n11_c0_0 :n11_c1_0"/>
    <junction id=":n11_21_0" type="internal" x="122.87" y="110.89" incLanes=":n11_8_0 n01_n11_1 n01_n11_2 n01_n11_3" intLanes=":n11_1_0 :n11_1_1 :n11_3_0 :n11_10_0 :n11_10_1 :n11_12_0 :n11_13_0 :n11_14_0 :n11_14_1 :n11_14_2 :n11_c1_0 :n11_c2_0"/>
    <junction id=":n11_22_0" type="internal" x="124.00" y="100.68" incLanes=":n11_9_0" intLanes=":n11_3_0 :n11_14_0 :n11_14_1 :n11_14_2 :n11_c1_0 :n11_c2_0"/>
    <junction id=":n11_23_0" type="internal" x="110.89" y="95.56" incLanes=":n11_12_0 n12_n11_1 n12_n11_2" intLanes=":n11_0_0 :n11_1_0 :n11_1_1 :n11_5_0 :n11_5_1 :n11_5_2 :n11_8_0 :n11_14_0 :n11_14_1 :n11_14_2 :n11_17_0 :n11_c2_0 :n11_c3_0"/>
    <junction id=":n11_24_0" type="internal" x="104.18" y="92.50" incLanes=":n11_13_0" intLanes=":n11_1_0 :n11_1_1 :n11_8_0 :n11_c2_0 :n11_c3_0"/>
    <junction id=":n11_25_0" type="internal" x="97.13" y="109.11" incLanes=":n11_17_0 n21_n11_1 n21_n11_2 n21_n11_3" intLanes=":n11_1_0 :n11_1_1 :n11_3_0 :n11_4_0 :n11_5_0 :n11_5_1 :n11_5_2 :n11_10_0 :n11_10_1 :n11_12_0 :n11_c0_0 :n11_c3_0"/>
    <junction id=":n12_18_0" type="internal" x="96.00" y="229.32" incLanes=":n12_0_0" intLanes=":n12_5_0 :n12_5_1 :n12_5_2 :n12_12_0 :n12_c0_0 :n12_c3_0"/>
    <junction id=":n12_19_0" type="internal" x="109.11" y="234.44" incLanes=":n12_3_0 n11_n12_1 n11_n12_2" intLanes=":n12_5_0 :n12_5_1 :n12_5_2 :n12_8_0 :n12_9_0 :n12_10_0 :n12_10_1 :n12_14_0 :n12_14_1 :n12_14_2 :n12_17_0 :n12_c0_0 :n12_c1_0"/>
    <junction id=":n12_20_0" type="internal" x="115.82" y="237.50" incLanes=":n12_4_0" intLanes=":n12_10_0 :n12_10_1 :n12_17_0 :n12_c0_0 :n12_c1_0"/>
    <junction id=":n12_21_0" type="internal" x="122.87" y="220.89" incLanes=":n12_8_0 n02_n12_1 n02_n12_2 n02_n12_3" intLanes=":n12_1_0 :n12_1_1 :n12_3_0 :n12_10_0 :n12_10_1 :n12_12_0 :n12_13_0 :n12_14_0 :n12_14_1 :n12_14_2 :n12_c1_0 :n12_c2_0"/>
    <junction id=":n12_22_0" type="internal" x="124.00" y="210.68" incLanes=":n12_9_0" intLanes=":n12_3_0 :n12_14_0 :n12_14_1 :n12_14_2 :n12_c1_0 :n12_c2_0"/>
    <junction id=":n12_23_0" type="internal" x="110.89" y="205.56" incLanes=":n12_12_0 n13_n12_1 n13_n12_2" intLanes=":n12_0_0 :n12_1_0 :n12_1_1 :n12_5_0 :n12_5_1 :n12_5_2 :n12_8_0 :n12_14_0 :n12_14_1 :n12_14_2 :n12_17_0 :n12_c2_0 :n12_c3_0"/>
    <junction id=":n12_24_0" type="internal" x="104.18" y="202.50" incLanes=":n12_13_0" intLanes=":n12_1_0 :n12_1_1 :n12_8_0 :n12_c2_0 :n12_c3_0"/>
    <junction id=":n12_25_0" type="internal" x="97.13" y="219.11" incLanes=":n12_17_0 bn_n12_1 bn_n12_2 bn_n12_3" intLanes=":n12_1_0 :n12_1_1 :n12_3_0 :n12_4_0 :n12_5_0 :n12_5_1 :n12_5_2 :n12_10_0 :n12_10_1 :n12_12_0 :n12_c0_0 :n12_c3_0"/>
    <junction id=":n13_8_0" type="internal" x="121.99" y="330.89" incLanes=":n13_2_0 n03_n13_1 n03_n13_2" intLanes=":n13_4_0 :n13_6_0 :n13_6_1 :n13_c0_0 :n13_c1_0"/>
    <junction id=":n13_9_0" type="internal" x="104.18" y="316.00" incLanes=":n13_5_0" intLanes=":n13_c1_0 :n13_c2_0"/>
    <junction id=":n20_8_0" type="internal" x="225.82" y="14.00" incLanes=":n20_2_0" intLanes=":n20_c0_0 :n20_c1_0"/>
    <junction id=":n20_9_0" type="internal" x="208.01" y="-0.89" incLanes=":n20_7_0 n30_n20_1 n30_n20_2" intLanes=":n20_1_0 :n20_3_0 :n20_3_1 :n20_c0_0 :n20_c2_0"/>
    <junction id=":n21_18_0" type="internal" x="206.00" y="119.32" incLanes=":n21_0_0" intLanes=":n21_5_0 :n21_5_1 :n21_5_2 :n21_12_0 :n21_c0_0 :n21_c3_0"/>
    <junction id=":n21_19_0" type="internal" x="219.11" y="124.44" incLanes=":n21_3_0 n20_n21_1 n20_n21_2" intLanes=":n21_5_0 :n21_5_1 :n21_5_2 :n21_8_0 :n21_9_0 :n21_10_0 :n21_10_1 :n21_14_0 :n21_14_1 :n21_14_2 :n21_17_0 :n21_c0_0 :n21_c1_0"/>
    <junction id=":n21_20_0" type="internal" x="225.82" y="127.50" incLanes=":n21_4_0" intLanes=":n21_10_0 :n21_10_1 :n21_17_0 :n21_c0_0 :n21_c1_0"/>
    <junction id=":n21_21_0" type="internal" x="232.87" y="110.89" incLanes=":n21_8_0 n11_n21_1 n11_n21_2 n11_n21_3" intLanes=":n21_1_0 :n21_1_1 :n21_3_0 :n21_10_0 :n21_10_1 :n21_12_0 :n21_13_0 :n21_14_0 :n21_14_1 :n21_14_2 :n21_c1_0 :n21_c2_0"/>
    <junction id=":n21_22_0" type="internal" x="234.00" y="100.68" incLanes=":n21_9_0" intLanes=":n21_3_0 :n21_14_0 :n21_14_1 :n21_14_2 :n21_c1_0 :n21_c2_0"/>
    <junction id=":n21_23_0" type="internal" x="220.89" y="95.56" incLanes=":n21_12_0 n22_n21_1 n22_n21_2" intLanes=":n21_0_0 :n21_1_0 :n21_1_1 :n21_5_0 :n21_5_1 :n21_5_2 :n21_8_0 :n21_14_0 :n21_14_1 :n21_14_2 :n21_17_0 :n21_c2_0 :n21_c3_0"/>
    <junction id=":n21_24_0" type="internal" x="214.18" y="92.50" incLanes=":n21_13_0" intLanes=":n21_1_0 :n21_1_1 :n21_8_0 :n21_c2_0 :n21_c3_0"/>
    <junction id=":n21_25_0" type="internal" x="207.13" y="109.11" incLanes=":n21_17_0 n31_n21_1 n31_n21_2 n31_n21_3" intLanes=":n21_1_0 :n21_1_1 :n21_3_0 :n21_4_0 :n21_5_0 :n21_5_1 :n21_5_2 :n21_10_0 :n21_10_1 :n21_12_0 :n21_c0_0 :n21_c3_0"/>
    <junction id=":n22_18_0" type="internal" x="206.00" y="229.32" incLanes=":n22_0_0" intLanes=":n22_5_0 :n22_5_1 :n22_5_2 :n22_12_0 :n22_c0_0 :n22_c3_0"/>
    <junction id=":n22_19_0" type="internal" x="219.11" y="234.44" incLanes=":n22_3_0 n21_n22_1 n21_n22_2" intLanes=":n22_5_0 :n22_5_1 :n22_5_2 :n22_8_0 :n22_9_0 :n22_10_0 :n22_10_1 :n22_14_0 :n22_14_1 :n22_14_2 :n22_17_0 :n22_c0_0 :n22_c1_0"/>
    <junction id=":n22_20_0" type="internal" x="225.82" y="237.50" incLanes=":n22_4_0" intLanes=":n22_10_0 :n22_10_1 :n22_17_0 :n22_c0_0 :n22_c1_0"/>
    <junction id=":n22_21_0" type="internal" x="232.87" y="220.89" incLanes=":n22_8_0 bn_n22_1 bn_n22_2 bn_n22_3" intLanes=":n22_1_0 :n22_1_1 :n22_3_0 :n22_10_0 :n22_10_1 :n22_12_0 :n22_13_0 :n22_14_0 :n22_14_1 :n22_14_2 :n22_c1_0 :n22_c2_0"/>
    <junction id=":n22_22_0" type="internal" x="234.00" y="210.68" incLanes=":n22_9_0" intLanes=":n22_3_0 :n22_14_0 :n22_14_1 :n22_14_2 :n22_c1_0 :n22_c2_0"/>
    <junction id=":n22_23_0" type="internal" x="220.89" y="205.56" incLanes=":n22_12_0 n23_n22_1 n23_n22_2" intLanes=":n22_0_0 :n22_1_0 :n22_1_1 :n22_5_0 :n22_5_1 :n22_5_2 :n22_8_0 :n22_14_0 :n22_14_1 :n22_14_2 :n22_17_0 :n22_c2_0 :n22_c3_0"/>
    <junction id=":n22_24_0" type="internal" x="214.18" y="202.50" incLanes=":n22_13_0" intLanes=":n22_1_0 :n22_1_1 :n22_8_0 :n22_c2_0 :n22_c3_0"/>
    <junction id=":n22_25_0" type="internal" x="207.13" y="219.11" incLanes=":n22_17_0 n32_n22_1 n32_n22_2 n32_n22_3" intLanes=":n22_1_0 :n22_1_1 :n22_3_0 :n22_4_0 :n22_5_0 :n22_5_1 :n22_5_2 :n22_10_0 :n22_10_1 :n22_12_0 :n22_c0_0 :n22_c3_0"/>
    <junction id=":n23_8_0" type="internal" x="231.99" y="330.89" incLanes=":n23_2_0 n13_n23_1 n13_n23_2" intLanes=":n23_4_0 :n23_6_0 :n23_6_1 :n23_c0_0 :n23_c1_0"/>
    <junction id=":n23_9_0" type="internal" x="214.18" y="316.00" incLanes=":n23_5_0" intLanes=":n23_c1_0 :n23_c2_0"/>
    <junction id=":n31_11_0" type="internal" x="324.18" y="92.50" incLanes=":n31_8_0" intLanes=":n31_2_0 :n31_2_1 :n31_c1_0 :n31_c2_0"/>
    <junction id=":n31_11_1" type="internal" x="327.68" y="92.50" incLanes=":n31_8_1" intLanes=":n31_2_0 :n31_2_1 :n31_c1_0 :n31_c2_0"/>
    <junction id=":n32_11_0" type="internal" x="324.18" y="202.50" incLanes=":n32_8_0" intLanes=":n32_2_0 :n32_2_1 :n32_c1_0 :n32_c2_0"/>
    <junction id=":n32_11_1" type="internal" x="327.68" y="202.50" incLanes=":n32_8_1" intLanes=":n32_2_0 :n32_2_1 :n32_c1_0 :n32_c2_0"/>

    <connection from="bn_bs" to="bs_n10" fromLane="0" toLane="1" via=":bs_0_0" dir="r" state="m"/>
    <connection from="bn_bs" to="bs_n20" fromLane="0" toLane="2" via=":bs_1_0" dir="l" state="m"/>
    <connection from="bn_n12" to="n12_n13" fromLane="1" toLane="1" via=":n12_4_0" tl="n12" linkIndex="4" dir="r" state="o"/>
    <connection from="bn_n12" to="n12_n02" fromLane="1" toLane="1" via=":n12_5_0" tl="n12" linkIndex="5" dir="s" state="o"/>
    <connection from="bn_n12" to="n12_n02" fromLane="2" toLane="2" via=":n12_5_1" tl="n12" linkIndex="6" dir="s" state="o"/>
    <connection from="bn_n12" to="n12_n02" fromLane="3" toLane="3" via=":n12_5_2" tl="n12" linkIndex="7" dir="s" state="o"/>
    <connection from="bn_n12" to="n12_n11" fromLane="3" toLane="2" via=":n12_8_0" tl="n12" linkIndex="8" dir="l" state="o"/>
    <connection from="bn_n22" to="n22_n21" fromLane="1" toLane="1" via=":n22_13_0" tl="n22" linkIndex="13" dir="r" state="o"/>
    <connection from="bn_n22" to="n22_n32" fromLane="1" toLane="1" via=":n22_14_0" tl="n22" linkIndex="14" dir="s" state="o"/>
    <connection from="bn_n22" to="n22_n32" fromLane="2" toLane="2" via=":n22_14_1" tl="n22" linkIndex="15" dir="s" state="o"/>
    <connection from="bn_n22" to="n22_n32" fromLane="3" toLane="3" via=":n22_14_2" tl="n22" linkIndex="16" dir="s" state="o"/>
    <connection from="bn_n22" to="n22_n23" fromLane="3" toLane="2" via=":n22_17_0" tl="n22" linkIndex="17" dir="l" state="o"/>
    <connection from="bs_bn" to="bn_n22" fromLane="0" toLane="1" via=":bn_4_0" dir="r" state="m"/>
    <connection from="bs_bn" to="bn_n12" fromLane="0" toLane="2" via=":bn_5_0" dir="l" state="m"/>
    <connection from="bs_bn" to="bn_n12" fromLane="0" toLane="3" via=":bn_5_1" dir="l" state="m"/>
    <connection from="bs_n10" to="n10_n11" fromLane="1" toLane="1" via=":n10_2_0" dir="r" state="m"/>
    <connection from="bs_n10" to="n10_n00" fromLane="1" toLane="1" via=":n10_3_0" dir="s" state="M"/>
    <connection from="bs_n10" to="n10_n00" fromLane="2" toLane="2" via=":n10_3_1" dir="s" state="M"/>
    <connection from="bs_n20" to="n20_n30" fromLane="1" toLane="1" via=":n20_5_0" dir="s" state="M"/>
    <connection from="bs_n20" to="n20_n30" fromLane="2" toLane="2" via=":n20_5_1" dir="s" state="M"/>
    <connection from="bs_n20" to="n20_n21" fromLane="2" toLane="2" via=":n20_7_0" dir="l" state="m"/>
    <connection from="n00.n01.n10" to="n00_n10" fromLane="1" toLane="1" via=":n00.n10_2_0" dir="s" state="M"/>
    <connection from="n00.n01.n10" to="n00_n10" fromLane="2" toLane="2" via=":n00.n10_2_1" dir="s" state="M"/>
    <connection from="n00.n10.n01" to="n00_n01" fromLane="1" toLane="1" via=":n00.n01_2_0" dir="s" state="M"/>
    <connection from="n00.n10.n01" to="n00_n01" fromLane="2" toLane="2" via=":n00.n01_2_1" dir="s" state="M"/>
    <connection from="n00_n01" to="n01_n11" fromLane="1" toLane="1" via=":n01_7_0" dir="r" state="m"/>
    <connection from="n00_n01" to="n01_n11" fromLane="2" toLane="2" via=":n01_7_1" dir="r" state="m"/>
    <connection from="n00_n01" to="n01_n02" fromLane="2" toLane="1" via=":n01_9_0" dir="s" state="m"/>
    <connection from="n00_n01" to="n01_n02" fromLane="2" toLane="2" via=":n01_9_1" dir="s" state="m"/>
    <connection from="n00_n10" to="n10_bs" fromLane="1" toLane="1" via=":n10_5_0" dir="s" state="M"/>
    <connection from="n00_n10" to="n10_bs" fromLane="2" toLane="2" via=":n10_5_1" dir="s" state="M"/>
    <connection from="n00_n10" to="n10_n11" fromLane="2" toLane="2" via=":n10_7_0" dir="l" state="m"/>
    <connection from="n01_n00" to="n00.n01.n10" fromLane="1" toLane="1" via=":n00.n01_0_0" dir="s" state="M"/>
    <connection from="n01_n00" to="n00.n01.n10" fromLane="2" toLane="2" via=":n00.n01_0_1" dir="s" state="M"/>
    <connection from="n01_n02" to="n02_n12" fromLane="1" toLane="1" via=":n02_7_0" dir="r" state="m"/>
    <connection from="n01_n02" to="n02_n12" fromLane="2" toLane="2" via=":n02_7_1" dir="r" state="m"/>
    <connection from="n01_n02" to="n02_n03" fromLane="2" toLane="1" via=":n02_9_0" dir="s" state="m"/>
    <connection from="n01_n02" to="n02_n03" fromLane="2" toLane="2" via=":n02_9_1" dir="s" state="m"/>
    <connection from="n01_n11" to="n11_n10" fromLane="1" toLane="1" via=":n11_13_0" tl="n11" linkIndex="13" dir="r" state="o"/>
    <connection from="n01_n11" to="n11_n21" fromLane="1" toLane="1" via=":n11_14_0" tl="n11" linkIndex="14" dir="s" state="o"/>
    <connection from="n01_n11" to="n11_n21" fromLane="2" toLane="2" via=":n11_14_1" tl="n11" linkIndex="15" dir="s" state="o"/>
    <connection from="n01_n11" to="n11_n21" fromLane="3" toLane="3" via=":n11_14_2" tl="n11" linkIndex="16" dir="s" state="o"/>
    <connection from="n01_n11" to="n11_n12" fromLane="3" toLane="2" via=":n11_17_0" tl="n11" linkIndex="17" dir="l" state="o"/>
    <connection from="n02_n01" to="n01_n00" fromLane="1" toLane="1" via=":n01_0_0" dir="s" state="m"/>
    <connection from="n02_n01" to="n01_n00" fromLane="2" toLane="2" via=":n01_0_1" dir="s" state="m"/>
    <connection from="n02_n01" to="n01_n11" fromLane="2" toLane="2" via=":n01_2_0" dir="l" state="m"/>
    <connection from="n02_n01" to="n01_n11" fromLane="2" toLane="3" via=":n01_2_1" dir="l" state="m"/>
    <connection from="n02_n03" to="n03.n02.n13" fromLane="1" toLane="1" via=":n03.n02_2_0" dir="s" state="M"/>
    <connection from="n02_n03" to="n03.n02.n13" fromLane="2" toLane="2" via=":n03.n02_2_1" dir="s" state="M"/>
    <connection from="n02_n12" to="n12_n11" fromLane="1" toLane="1" via=":n12_13_0" tl="n12" linkIndex="13" dir="r" state="o"/>
    <connection from="n02_n12" to="n12_bn" fromLane="1" toLane="1" via=":n12_14_0" tl="n12" linkIndex="14" dir="s" state="o"/>
    <connection from="n02_n12" to="n12_bn" fromLane="2" toLane="2" via=":n12_14_1" tl="n12" linkIndex="15" dir="s" state="o"/>
    <connection from="n02_n12" to="n12_bn" fromLane="3" toLane="3" via=":n12_14_2" tl="n12" linkIndex="16" dir="s" state="o"/>
    <connection from="n02_n12" to="n12_n13" fromLane="3" toLane="2" via=":n12_17_0" tl="n12" linkIndex="17" dir="l" state="o"/>
    <connection from="n03.n02.n13" to="n03_n13" fromLane="1" toLane="1" via=":n03.n13_2_0" dir="s" state="M"/>
    <connection from="n03.n02.n13" to="n03_n13" fromLane="2" toLane="2" via=":n03.n13_2_1" dir="s" state="M"/>
    <connection from="n03.n13.n02" to="n03_n02" fromLane="1" toLane="1" via=":n03.n02_0_0" dir="s" state="M"/>
    <connection from="n03.n13.n02" to="n03_n02" fromLane="2" toLane="2" via=":n03.n02_0_1" dir="s" state="M"/>
    <connection from="n03_n02" to="n02_n01" fromLane="1" toLane="1" via=":n02_0_0" dir="s" state="m"/>
    <connection from="n03_n02" to="n02_n01" fromLane="2" toLane="2" via=":n02_0_1" dir="s" state="m"/>
    <connection from="n03_n02" to="n02_n12" fromLane="2" toLane="2" via=":n02_2_0" dir="l" state="m"/>
    <connection from="n03_n02" to="n02_n12" fromLane="2" toLane="3" via=":n02_2_1" dir="l" state="m"/>
    <connection from="n03_n13" to="n13_n12" fromLane="1" toLane="1" via=":n13_5_0" dir="r" state="m"/>
    <connection from="n03_n13" to="n13_n23" fromLane="1" toLane="1" via=":n13_6_0" dir="s" state="M"/>
    <connection from="n03_n13" to="n13_n23" fromLane="2" toLane="2" via=":n13_6_1" dir="s" state="M"/>
    <connection from="n10_bs" to="bs_n20" fromLane="1" toLane="1" via=":bs_5_0" dir="s" state="M"/>
    <connection from="n10_bs" to="bs_n20" fromLane="2" toLane="2" via=":bs_5_1" dir="s" state="M"/>
    <connection from="n10_bs" to="bs_bn" fromLane="2" toLane="0" via=":bs_7_0" dir="l" state="m"/>
    <connection from="n10_n00" to="n00.n10.n01" fromLane="1" toLane="1" via=":n00.n10_0_0" dir="s" state="M"/>
    <connection from="n10_n00" to="n00.n10.n01" fromLane="2" toLane="2" via=":n00.n10_0_1" dir="s" state="M"/>
    <connection from="n10_n11" to="n11_n21" fromLane="1" toLane="1" via=":n11_9_0" tl="n11" linkIndex="9" dir="r" state="o"/>
    <connection from="n10_n11" to="n11_n12" fromLane="1" toLane="1" via=":n11_10_0" tl="n11" linkIndex="10" dir="s" state="o"/>
    <connection from="n10_n11" to="n11_n12" fromLane="2" toLane="2" via=":n11_10_1" tl="n11" linkIndex="11" dir="s" state="o"/>
    <connection from="n10_n11" to="n11_n01" fromLane="2" toLane="3" via=":n11_12_0" tl="n11" linkIndex="12" dir="l" state="o"/>
    <connection from="n11_n01" to="n01_n02" fromLane="1" toLane="1" via=":n01_4_0" dir="r" state="m"/>
    <connection from="n11_n01" to="n01_n02" fromLane="2" toLane="2" via=":n01_4_1" dir="r" state="m"/>
    <connection from="n11_n01" to="n01_n00" fromLane="3" toLane="2" via=":n01_6_0" dir="l" state="m"/>
    <connection from="n11_n10" to="n10_n00" fromLane="1" toLane="1" via=":n10_0_0" dir="r" state="m"/>
    <connection from="n11_n10" to="n10_bs" fromLane="2" toLane="2" via=":n10_1_0" dir="l" state="m"/>
    <connection from="n11_n12" to="n12_bn" fromLane="1" toLane="1" via=":n12_9_0" tl="n12" linkIndex="9" dir="r" state="o"/>
    <connection from="n11_n12" to="n12_n13" fromLane="1" toLane="1" via=":n12_10_0" tl="n12" linkIndex="10" dir="s" state="o"/>
    <connection from="n11_n12" to="n12_n13" fromLane="2" toLane="2" via=":n12_10_1" tl="n12" linkIndex="11" dir="s" state="o"/>
    <connection from="n11_n12" to="n12_n02" fromLane="2" toLane="3" via=":n12_12_0" tl="n12" linkIndex="12" dir="l" state="o"/>
    <connection from="n11_n21" to="n21_n20" fromLane="1" toLane="1" via=":n21_13_0" tl="n21" linkIndex="13" dir="r" state="o"/>
    <connection from="n11_n21" to="n21_n31" fromLane="1" toLane="1" via=":n21_14_0" tl="n21" linkIndex="14" dir="s" state="o"/>
    <connection from="n11_n21" to="n21_n31" fromLane="2" toLane="2" via=":n21_14_1" tl="n21" linkIndex="15" dir="s" state="o"/>
    <connection from="n11_n21" to="n21_n31" fromLane="3" toLane="3" via=":n21_14_2" tl="n21" linkIndex="16" dir="s" state="o"/>
    <connection from="n11_n21" to="n21_n22" fromLane="3" toLane="2" via=":n21_17_0" tl="n21" linkIndex="17" dir="l" state="o"/>
    <connection from="n12_bn" to="bn_bs" fromLane="1" toLane="0" via=":bn_7_0" dir="r" state="m"/>
    <connection from="n12_bn" to="bn_n22" fromLane="1" toLane="1" via=":bn_8_0" dir="s" state="M"/>
    <connection from="n12_bn" to="bn_n22" fromLane="2" toLane="2" via=":bn_8_1" dir="s" state="M"/>
    <connection from="n12_bn" to="bn_n22" fromLane="3" toLane="3" via=":bn_8_2" dir="s" state="M"/>
    <connection from="n12_n02" to="n02_n03" fromLane="1" toLane="1" via=":n02_4_0" dir="r" state="m"/>
    <connection from="n12_n02" to="n02_n03" fromLane="2" toLane="2" via=":n02_4_1" dir="r" state="m"/>
    <connection from="n12_n02" to="n02_n01" fromLane="3" toLane="2" via=":n02_6_0" dir="l" state="m"/>
    <connection from="n12_n11" to="n11_n01" fromLane="1" toLane="1" via=":n11_0_0" tl="n11" linkIndex="0" dir="r" state="o"/>
    <connection from="n12_n11" to="n11_n10" fromLane="1" toLane="1" via=":n11_1_0" tl="n11" linkIndex="1" dir="s" state="o"/>
    <connection from="n12_n11" to="n11_n10" fromLane="2" toLane="2" via=":n11_1_1" tl="n11" linkIndex="2" dir="s" state="o"/>
    <connection from="n12_n11" to="n11_n21" fromLane="2" toLane="3" via=":n11_3_0" tl="n11" linkIndex="3" dir="l" state="o"/>
    <connection from="n12_n13" to="n13_n23" fromLane="1" toLane="1" via=":n13_3_0" dir="r" state="m"/>
    <connection from="n12_n13" to="n13_n03" fromLane="2" toLane="2" via=":n13_4_0" dir="l" state="m"/>
    <connection from="n13_n03" to="n03.n13.n02" fromLane="1" toLane="1" via=":n03.n13_0_0" dir="s" state="M"/>
    <connection from="n13_n03" to="n03.n13.n02" fromLane="2" toLane="2" via=":n03.n13_0_1" dir="s" state="M"/>
    <connection from="n13_n12" to="n12_n02" fromLane="1" toLane="1" via=":n12_0_0" tl="n12" linkIndex="0" dir="r" state="o"/>
    <connection from="n13_n12" to="n12_n11" fromLane="1" toLane="1" via=":n12_1_0" tl="n12" linkIndex="1" dir="s" state="o"/>
    <connection from="n13_n12" to="n12_n11" fromLane="2" toLane="2" via=":n12_1_1" tl="n12" linkIndex="2" dir="s" state="o"/>
    <connection from="n13_n12" to="n12_bn" fromLane="2" toLane="3" via=":n12_3_0" tl="n12" linkIndex="3" dir="l" state="o"/>
    <connection from="n13_n23" to="n23_n22" fromLane="1" toLane="1" via=":n23_5_0" dir="r" state="m"/>
    <connection from="n13_n23" to="n23_n33" fromLane="1" toLane="1" via=":n23_6_0" dir="s" state="M"/>
    <connection from="n13_n23" to="n23_n33" fromLane="2" toLane="2" via=":n23_6_1" dir="s" state="M"/>
    <connection from="n20_bs" to="bs_bn" fromLane="1" toLane="0" via=":bs_2_0" dir="r" state="m"/>
    <connection from="n20_bs" to="bs_n10" fromLane="1" toLane="1" via=":bs_3_0" dir="s" state="M"/>
    <connection from="n20_bs" to="bs_n10" fromLane="2" toLane="2" via=":bs_3_1" dir="s" state="M"/>
    <connection from="n20_n21" to="n21_n31" fromLane="1" toLane="1" via=":n21_9_0" tl="n21" linkIndex="9" dir="r" state="o"/>
    <connection from="n20_n21" to="n21_n22" fromLane="1" toLane="1" via=":n21_10_0" tl="n21" linkIndex="10" dir="s" state="o"/>
    <connection from="n20_n21" to="n21_n22" fromLane="2" toLane="2" via=":n21_10_1" tl="n21" linkIndex="11" dir="s" state="o"/>
    <connection from="n20_n21" to="n21_n11" fromLane="2" toLane="3" via=":n21_12_0" tl="n21" linkIndex="12" dir="l" state="o"/>
    <connection from="n20_n30" to="n30.n20.n31" fromLane="1" toLane="1" via=":n30.n20_2_0" dir="s" state="M"/>
    <connection from="n20_n30" to="n30.n20.n31" fromLane="2" toLane="2" via=":n30.n20_2_1" dir="s" state="M"/>
    <connection from="n21_n11" to="n11_n12" fromLane="1" toLane="1" via=":n11_4_0" tl="n11" linkIndex="4" dir="r" state="o"/>
    <connection from="n21_n11" to="n11_n01" fromLane="1" toLane="1" via=":n11_5_0" tl="n11" linkIndex="5" dir="s" state="o"/>
    <connection from="n21_n11" to="n11_n01" fromLane="2" toLane="2" via=":n11_5_1" tl="n11" linkIndex="6" dir="s" state="o"/>
    <connection from="n21_n11" to="n11_n01" fromLane="3" toLane="3" via=":n11_5_2" tl="n11" linkIndex="7" dir="s" state="o"/>
    <connection from="n21_n11" to="n11_n10" fromLane="3" toLane="2" via=":n11_8_0" tl="n11" linkIndex="8" dir="l" state="o"/>
    <connection from="n21_n20" to="n20_bs" fromLane="1" toLane="1" via=":n20_0_0" dir="r" state="m"/>
    <connection from="n21_n20" to="n20_n30" fromLane="2" toLane="2" via=":n20_1_0" dir="l" state="m"/>
    <connection from="n21_n22" to="n22_n32" fromLane="1" toLane="1" via=":n22_9_0" tl="n22" linkIndex="9" dir="r" state="o"/>
    <connection from="n21_n22" to="n22_n23" fromLane="1" toLane="1" via=":n22_10_0" tl="n22" linkIndex="10" dir="s" state="o"/>
    <connection from="n21_n22" to="n22_n23" fromLane="2" toLane="2" via=":n22_10_1" tl="n22" linkIndex="11" dir="s" state="o"/>
    <connection from="n21_n22" to="n22_bn" fromLane="2" toLane="3" via=":n22_12_0" tl="n22" linkIndex="12" dir="l" state="o"/>
    <connection from="n21_n31" to="n31_n30" fromLane="1" toLane="1" via=":n31_8_0" dir="r" state="m"/>
    <connection from="n21_n31" to="n31_n30" fromLane="2" toLane="2" via=":n31_8_1" dir="r" state="m"/>
    <connection from="n21_n31" to="n31_n32" fromLane="3" toLane="2" via=":n31_10_0" dir="l" state="m"/>
    <connection from="n22_bn" to="bn_n12" fromLane="1" toLane="1" via=":bn_0_0" dir="s" state="M"/>
    <connection from="n22_bn" to="bn_n12" fromLane="2" toLane="2" via=":bn_0_1" dir="s" state="M"/>
    <connection from="n22_bn" to="bn_n12" fromLane="3" toLane="3" via=":bn_0_2" dir="s" state="M"/>
    <connection from="n22_bn" to="bn_bs" fromLane="3" toLane="0" via=":bn_3_0" dir="l" state="m"/>
    <connection from="n22_n21" to="n21_n11" fromLane="1" toLane="1" via=":n21_0_0" tl="n21" linkIndex="0" dir="r" state="o"/>
    <connection from="n22_n21" to="n21_n20" fromLane="1" toLane="1" via=":n21_1_0" tl="n21" linkIndex="1" dir="s" state="o"/>
    <connection from="n22_n21" to="n21_n20" fromLane="2" toLane="2" via=":n21_1_1" tl="n21" linkIndex="2" dir="s" state="o"/>
    <connection from="n22_n21" to="n21_n31" fromLane="2" toLane="3" via=":n21_3_0" tl="n21" linkIndex="3" dir="l" state="o"/>
    <connection from="n22_n23" to="n23_n33" fromLane="1" toLane="1" via=":n23_3_0" dir="r" state="m"/>
    <connection from="n22_n23" to="n23_n13" fromLane="2" toLane="2" via=":n23_4_0" dir="l" state="m"/>
    <connection from="n22_n32" to="n32_n31" fromLane="1" toLane="1" via=":n32_8_0" dir="r" state="m"/>
    <connection from="n22_n32" to="n32_n31" fromLane="2" toLane="2" via=":n32_8_1" dir="r" state="m"/>
    <connection from="n22_n32" to="n32_n33" fromLane="3" toLane="2" via=":n32_10_0" dir="l" state="m"/>
    <connection from="n23_n13" to="n13_n03" fromLane="1" toLane="1" via=":n13_0_0" dir="s" state="M"/>
    <connection from="n23_n13" to="n13_n03" fromLane="2" toLane="2" via=":n13_0_1" dir="s" state="M"/>
    <connection from="n23_n13" to="n13_n12" fromLane="2" toLane="2" via=":n13_2_0" dir="l" state="m"/>
    <connection from="n23_n22" to="n22_bn" fromLane="1" toLane="1" via=":n22_0_0" tl="n22" linkIndex="0" dir="r" state="o"/>
    <connection from="n23_n22" to="n22_n21" fromLane="1" toLane="1" via=":n22_1_0" tl="n22" linkIndex="1" dir="s" state="o"/>
    <connection from="n23_n22" to="n22_n21" fromLane="2" toLane="2" via=":n22_1_1" tl="n22" linkIndex="2" dir="s" state="o"/>
    <connection from="n23_n22" to="n22_n32" fromLane="2" toLane="3" via=":n22_3_0" tl="n22" linkIndex="3" dir="l" state="o"/>
    <connection from="n23_n33" to="n33.n23.n32" fromLane="1" toLane="1" via=":n33.n23_2_0" dir="s" state="M"/>
    <connection from="n23_n33" to="n33.n23.n32" fromLane="2" toLane="2" via=":n33.n23_2_1" dir="s" state="M"/>
    <connection from="n30.n20.n31" to="n30_n31" fromLane="1" toLane="1" via=":n30.n31_2_0" dir="s" state="M"/>
    <connection from="n30.n20.n31" to="n30_n31" fromLane="2" toLane="2" via=":n30.n31_2_1" dir="s" state="M"/>
    <connection from="n30.n31.n20" to="n30_n20" fromLane="1" toLane="1" via=":n30.n20_0_0" dir="s" state="M"/>
    <connection from="n30.n31.n20" to="n30_n20" fromLane="2" toLane="2" via=":n30.n20_0_1" dir="s" state="M"/>
    <connection from="n30_n20" to="n20_n21" fromLane="1" toLane="1" via=":n20_2_0" dir="r" state="m"/>
    <connection from="n30_n20" to="n20_bs" fromLane="1" toLane="1" via=":n20_3_0" dir="s" state="M"/>
    <connection from="n30_n20" to="n20_bs" fromLane="2" toLane="2" via=":n20_3_1" dir="s" state="M"/>
    <connection from="n30_n31" to="n31_n32" fromLane="1" toLane="1" via=":n31_4_0" dir="s" state="m"/>
    <connection from="n30_n31" to="n31_n32" fromLane="2" toLane="2" via=":n31_4_1" dir="s" state="m"/>
    <connection from="n30_n31" to="n31_n21" fromLane="2" toLane="2" via=":n31_6_0" dir="l" state="m"/>
    <connection from="n30_n31" to="n31_n21" fromLane="2" toLane="3" via=":n31_6_1" dir="l" state="m"/>
    <connection from="n31_n21" to="n21_n22" fromLane="1" toLane="1" via=":n21_4_0" tl="n21" linkIndex="4" dir="r" state="o"/>
    <connection from="n31_n21" to="n21_n11" fromLane="1" toLane="1" via=":n21_5_0" tl="n21" linkIndex="5" dir="s" state="o"/>
    <connection from="n31_n21" to="n21_n11" fromLane="2" toLane="2" via=":n21_5_1" tl="n21" linkIndex="6" dir="s" state="o"/>
    <connection from="n31_n21" to="n21_n11" fromLane="3" toLane="3" via=":n21_5_2" tl="n21" linkIndex="7" dir="s" state="o"/>
    <connection from="n31_n21" to="n21_n20" fromLane="3" toLane="2" via=":n21_8_0" tl="n21" linkIndex="8" dir="l" state="o"/>
    <connection from="n31_n30" to="n30.n31.n20" fromLane="1" toLane="1" via=":n30.n31_0_0" dir="s" state="M"/>
    <connection from="n31_n30" to="n30.n31.n20" fromLane="2" toLane="2" via=":n30.n31_0_1" dir="s" state="M"/>
    <connection from="n31_n32" to="n32_n33" fromLane="1" toLane="1" via=":n32_4_0" dir="s" state="m"/>
    <connection from="n31_n32" to="n32_n33" fromLane="2" toLane="2" via=":n32_4_1" dir="s" state="m"/>
    <connection from="n31_n32" to="n32_n22" fromLane="2" toLane="2" via=":n32_6_0" dir="l" state="m"/>
    <connection from="n31_n32" to="n32_n22" fromLane="2" toLane="3" via=":n32_6_1" dir="l" state="m"/>
    <connection from="n32_n22" to="n22_n23" fromLane="1" toLane="1" via=":n22_4_0" tl="n22" linkIndex="4" dir="r" state="o"/>
    <connection from="n32_n22" to="n22_bn" fromLane="1" toLane="1" via=":n22_5_0" tl="n22" linkIndex="5" dir="s" state="o"/>
    <connection from="n32_n22" to="n22_bn" fromLane="2" toLane="2" via=":n22_5_1" tl="n22" linkIndex="6" dir="s" state="o"/>
    <connection from="n32_n22" to="n22_bn" fromLane="3" toLane="3" via=":n22_5_2" tl="n22" linkIndex="7" dir="s" state="o"/>
    <connection from="n32_n22" to="n22_n21" fromLane="3" toLane="2" via=":n22_8_0" tl="n22" linkIndex="8" dir="l" state="o"/>
    <connection from="n32_n31" to="n31_n21" fromLane="1" toLane="1" via=":n31_0_0" dir="r" state="m"/>
    <connection from="n32_n31" to="n31_n21" fromLane="2" toLane="2" via=":n31_0_1" dir="r" state="m"/>
    <connection from="n32_n31" to="n31_n30" fromLane="2" toLane="1" via=":n31_2_0" dir="s" state="m"/>
    <connection from="n32_n31" to="n31_n30" fromLane="2" toLane="2" via=":n31_2_1" dir="s" state="m"/>
    <connection from="n32_n33" to="n33.n32.n23" fromLane="1" toLane="1" via=":n33.n32_0_0" dir="s" state="M"/>
    <connection from="n32_n33" to="n33.n32.n23" fromLane="2" toLane="2" via=":n33.n32_0_1" dir="s" state="M"/>
    <connection from="n33.n23.n32" to="n33_n32" fromLane="1" toLane="1" via=":n33.n32_2_0" dir="s" state="M"/>
    <connection from="n33.n23.n32" to="n33_n32" fromLane="2" toLane="2" via=":n33.n32_2_1" dir="s" state="M"/>
    <connection from="n33.n32.n23" to="n33_n23" fromLane="1" toLane="1" via=":n33.n23_0_0" dir="s" state="M"/>
    <connection from="n33.n32.n23" to="n33_n23" fromLane="2" toLane="2" via=":n33.n23_0_1" dir="s" state="M"/>
    <connection from="n33_n23" to="n23_n13" fromLane="1" toLane="1" via=":n23_0_0" dir="s" state="M"/>
    <connection from="n33_n23" to="n23_n13" fromLane="2" toLane="2" via=":n23_0_1" dir="s" state="M"/>
    <connection from="n33_n23" to="n23_n22" fromLane="2" toLane="2" via=":n23_2_0" dir="l" state="m"/>
    <connection from="n33_n32" to="n32_n22" fromLane="1" toLane="1" via=":n32_0_0" dir="r" state="m"/>
    <connection from="n33_n32" to="n32_n22" fromLane="2" toLane="2" via=":n32_0_1" dir="r" state="m"/>
    <connection from="n33_n32" to="n32_n31" fromLane="2" toLane="1" via=":n32_2_0" dir="s" state="m"/>
    <connection from="n33_n32" to="n32_n31" fromLane="2" toLane="2" via=":n32_2_1" dir="s" state="m"/>

    <connection from=":bn_0" to="bn_n12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":bn_0" to="bn_n12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":bn_0" to="bn_n12" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":bn_3" to="bn_bs" fromLane="0" toLane="0" via=":bn_11_0" dir="l" state="m"/>
    <connection from=":bn_11" to="bn_bs" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":bn_4" to="bn_n22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":bn_5" to="bn_n12" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":bn_5" to="bn_n12" fromLane="1" toLane="3" dir="l" state="M"/>
    <connection from=":bn_7" to="bn_bs" fromLane="0" toLane="0" via=":bn_12_0" dir="r" state="m"/>
    <connection from=":bn_12" to="bn_bs" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":bn_8" to="bn_n22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":bn_8" to="bn_n22" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":bn_8" to="bn_n22" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":bs_0" to="bs_n10" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":bs_1" to="bs_n20" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":bs_2" to="bs_bn" fromLane="0" toLane="0" via=":bs_8_0" dir="r" state="m"/>
    <connection from=":bs_8" to="bs_bn" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":bs_3" to="bs_n10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":bs_3" to="bs_n10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":bs_5" to="bs_n20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":bs_5" to="bs_n20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":bs_7" to="bs_bn" fromLane="0" toLane="0" via=":bs_9_0" dir="l" state="m"/>
    <connection from=":bs_9" to="bs_bn" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":n00.n01_0" to="n00.n01.n10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n00.n01_0" to="n00.n01.n10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n00.n01_2" to="n00_n01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n00.n01_2" to="n00_n01" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n00.n10_0" to="n00.n10.n01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n00.n10_0" to="n00.n10.n01" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n00.n10_2" to="n00_n10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n00.n10_2" to="n00_n10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n01_0" to="n01_n00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n01_0" to="n01_n00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n01_2" to="n01_n11" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n01_2" to="n01_n11" fromLane="1" toLane="3" dir="l" state="M"/>
    <connection from=":n01_4" to="n01_n02" fromLane="0" toLane="1" via=":n01_11_0" dir="r" state="m"/>
    <connection from=":n01_11" to="n01_n02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n01_4" to="n01_n02" fromLane="1" toLane="2" via=":n01_11_1" dir="r" state="m"/>
    <connection from=":n01_11" to="n01_n02" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":n01_6" to="n01_n00" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n01_7" to="n01_n11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n01_7" to="n01_n11" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":n01_9" to="n01_n02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n01_9" to="n01_n02" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n02_0" to="n02_n01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n02_0" to="n02_n01" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n02_2" to="n02_n12" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n02_2" to="n02_n12" fromLane="1" toLane="3" dir="l" state="M"/>
    <connection from=":n02_4" to="n02_n03" fromLane="0" toLane="1" via=":n02_11_0" dir="r" state="m"/>
    <connection from=":n02_11" to="n02_n03" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n02_4" to="n02_n03" fromLane="1" toLane="2" via=":n02_11_1" dir="r" state="m"/>
    <connection from=":n02_11" to="n02_n03" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":n02_6" to="n02_n01" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n02_7" to="n02_n12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n02_7" to="n02_n12" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":n02_9" to="n02_n03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n02_9" to="n02_n03" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n03.n02_0" to="n03_n02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n03.n02_0" to="n03_n02" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n03.n02_2" to="n03.n02.n13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n03.n02_2" to="n03.n02.n13" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n03.n13_0" to="n03.n13.n02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n03.n13_0" to="n03.n13.n02" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n03.n13_2" to="n03_n13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n03.n13_2" to="n03_n13" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n10_0" to="n10_n00" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n10_1" to="n10_bs" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n10_2" to="n10_n11" fromLane="0" toLane="1" via=":n10_8_0" dir="r" state="m"/>
    <connection from=":n10_8" to="n10_n11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n10_3" to="n10_n00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n10_3" to="n10_n00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n10_5" to="n10_bs" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n10_5" to="n10_bs" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n10_7" to="n10_n11" fromLane="0" toLane="2" via=":n10_9_0" dir="l" state="m"/>
    <connection from=":n10_9" to="n10_n11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n11_0" to="n11_n01" fromLane="0" toLane="1" via=":n11_18_0" dir="r" state="m"/>
    <connection from=":n11_18" to="n11_n01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n11_1" to="n11_n10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n11_1" to="n11_n10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n11_3" to="n11_n21" fromLane="0" toLane="3" via=":n11_19_0" dir="l" state="m"/>
    <connection from=":n11_19" to="n11_n21" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":n11_4" to="n11_n12" fromLane="0" toLane="1" via=":n11_20_0" dir="r" state="m"/>
    <connection from=":n11_20" to="n11_n12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n11_5" to="n11_n01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n11_5" to="n11_n01" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n11_5" to="n11_n01" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n11_8" to="n11_n10" fromLane="0" toLane="2" via=":n11_21_0" dir="l" state="m"/>
    <connection from=":n11_21" to="n11_n10" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n11_9" to="n11_n21" fromLane="0" toLane="1" via=":n11_22_0" dir="r" state="m"/>
    <connection from=":n11_22" to="n11_n21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n11_10" to="n11_n12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n11_10" to="n11_n12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n11_12" to="n11_n01" fromLane="0" toLane="3" via=":n11_23_0" dir="l" state="m"/>
    <connection from=":n11_23" to="n11_n01" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":n11_13" to="n11_n10" fromLane="0" toLane="1" via=":n11_24_0" dir="r" state="m"/>
    <connection from=":n11_24" to="n11_n10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n11_14" to="n11_n21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n11_14" to="n11_n21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n11_14" to="n11_n21" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n11_17" to="n11_n12" fromLane="0" toLane="2" via=":n11_25_0" dir="l" state="m"/>
    <connection from=":n11_25" to="n11_n12" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n12_0" to="n12_n02" fromLane="0" toLane="1" via=":n12_18_0" dir="r" state="m"/>
    <connection from=":n12_18" to="n12_n02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n12_1" to="n12_n11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_1" to="n12_n11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n12_3" to="n12_bn" fromLane="0" toLane="3" via=":n12_19_0" dir="l" state="m"/>
    <connection from=":n12_19" to="n12_bn" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":n12_4" to="n12_n13" fromLane="0" toLane="1" via=":n12_20_0" dir="r" state="m"/>
    <connection from=":n12_20" to="n12_n13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n12_5" to="n12_n02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_5" to="n12_n02" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n12_5" to="n12_n02" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n12_8" to="n12_n11" fromLane="0" toLane="2" via=":n12_21_0" dir="l" state="m"/>
    <connection from=":n12_21" to="n12_n11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n12_9" to="n12_bn" fromLane="0" toLane="1" via=":n12_22_0" dir="r" state="m"/>
    <connection from=":n12_22" to="n12_bn" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n12_10" to="n12_n13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_10" to="n12_n13" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n12_12" to="n12_n02" fromLane="0" toLane="3" via=":n12_23_0" dir="l" state="m"/>
    <connection from=":n12_23" to="n12_n02" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":n12_13" to="n12_n11" fromLane="0" toLane="1" via=":n12_24_0" dir="r" state="m"/>
    <connection from=":n12_24" to="n12_n11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n12_14" to="n12_bn" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_14" to="n12_bn" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n12_14" to="n12_bn" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n12_17" to="n12_n13" fromLane="0" toLane="2" via=":n12_25_0" dir="l" state="m"/>
    <connection from=":n12_25" to="n12_n13" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n13_0" to="n13_n03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n13_0" to="n13_n03" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n13_2" to="n13_n12" fromLane="0" toLane="2" via=":n13_8_0" dir="l" state="m"/>
    <connection from=":n13_8" to="n13_n12" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n13_3" to="n13_n23" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n13_4" to="n13_n03" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n13_5" to="n13_n12" fromLane="0" toLane="1" via=":n13_9_0" dir="r" state="m"/>
    <connection from=":n13_9" to="n13_n12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n13_6" to="n13_n23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n13_6" to="n13_n23" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n20_0" to="n20_bs" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n20_1" to="n20_n30" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n20_2" to="n20_n21" fromLane="0" toLane="1" via=":n20_8_0" dir="r" state="m"/>
    <connection from=":n20_8" to="n20_n21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n20_3" to="n20_bs" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n20_3" to="n20_bs" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n20_5" to="n20_n30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n20_5" to="n20_n30" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n20_7" to="n20_n21" fromLane="0" toLane="2" via=":n20_9_0" dir="l" state="m"/>
    <connection from=":n20_9" to="n20_n21" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n21_0" to="n21_n11" fromLane="0" toLane="1" via=":n21_18_0" dir="r" state="m"/>
    <connection from=":n21_18" to="n21_n11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_1" to="n21_n20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_1" to="n21_n20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n21_3" to="n21_n31" fromLane="0" toLane="3" via=":n21_19_0" dir="l" state="m"/>
    <connection from=":n21_19" to="n21_n31" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":n21_4" to="n21_n22" fromLane="0" toLane="1" via=":n21_20_0" dir="r" state="m"/>
    <connection from=":n21_20" to="n21_n22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_5" to="n21_n11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_5" to="n21_n11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n21_5" to="n21_n11" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n21_8" to="n21_n20" fromLane="0" toLane="2" via=":n21_21_0" dir="l" state="m"/>
    <connection from=":n21_21" to="n21_n20" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n21_9" to="n21_n31" fromLane="0" toLane="1" via=":n21_22_0" dir="r" state="m"/>
    <connection from=":n21_22" to="n21_n31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_10" to="n21_n22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_10" to="n21_n22" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n21_12" to="n21_n11" fromLane="0" toLane="3" via=":n21_23_0" dir="l" state="m"/>
    <connection from=":n21_23" to="n21_n11" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":n21_13" to="n21_n20" fromLane="0" toLane="1" via=":n21_24_0" dir="r" state="m"/>
    <connection from=":n21_24" to="n21_n20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_14" to="n21_n31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_14" to="n21_n31" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n21_14" to="n21_n31" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n21_17" to="n21_n22" fromLane="0" toLane="2" via=":n21_25_0" dir="l" state="m"/>
    <connection from=":n21_25" to="n21_n22" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n22_0" to="n22_bn" fromLane="0" toLane="1" via=":n22_18_0" dir="r" state="m"/>
    <connection from=":n22_18" to="n22_bn" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_1" to="n22_n21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_1" to="n22_n21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n22_3" to="n22_n32" fromLane="0" toLane="3" via=":n22_19_0" dir="l" state="m"/>
    <connection from=":n22_19" to="n22_n32" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":n22_4" to="n22_n23" fromLane="0" toLane="1" via=":n22_20_0" dir="r" state="m"/>
    <connection from=":n22_20" to="n22_n23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_5" to="n22_bn" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_5" to="n22_bn" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n22_5" to="n22_bn" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n22_8" to="n22_n21" fromLane="0" toLane="2" via=":n22_21_0" dir="l" state="m"/>
    <connection from=":n22_21" to="n22_n21" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n22_9" to="n22_n32" fromLane="0" toLane="1" via=":n22_22_0" dir="r" state="m"/>
    <connection from=":n22_22" to="n22_n32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_10" to="n22_n23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_10" to="n22_n23" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n22_12" to="n22_bn" fromLane="0" toLane="3" via=":n22_23_0" dir="l" state="m"/>
    <connection from=":n22_23" to="n22_bn" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":n22_13" to="n22_n21" fromLane="0" toLane="1" via=":n22_24_0" dir="r" state="m"/>
    <connection from=":n22_24" to="n22_n21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_14" to="n22_n32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_14" to="n22_n32" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n22_14" to="n22_n32" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n22_17" to="n22_n23" fromLane="0" toLane="2" via=":n22_25_0" dir="l" state="m"/>
    <connection from=":n22_25" to="n22_n23" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n23_0" to="n23_n13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n23_0" to="n23_n13" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n23_2" to="n23_n22" fromLane="0" toLane="2" via=":n23_8_0" dir="l" state="m"/>
    <connection from=":n23_8" to="n23_n22" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n23_3" to="n23_n33" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n23_4" to="n23_n13" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n23_5" to="n23_n22" fromLane="0" toLane="1" via=":n23_9_0" dir="r" state="m"/>
    <connection from=":n23_9" to="n23_n22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n23_6" to="n23_n33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n23_6" to="n23_n33" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n30.n20_0" to="n30_n20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n30.n20_0" to="n30_n20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n30.n20_2" to="n30.n20.n31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n30.n20_2" to="n30.n20.n31" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n30.n31_0" to="n30.n31.n20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n30.n31_0" to="n30.n31.n20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n30.n31_2" to="n30_n31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n30.n31_2" to="n30_n31" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n31_0" to="n31_n21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n31_0" to="n31_n21" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":n31_2" to="n31_n30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n31_2" to="n31_n30" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n31_4" to="n31_n32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n31_4" to="n31_n32" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n31_6" to="n31_n21" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n31_6" to="n31_n21" fromLane="1" toLane="3" dir="l" state="M"/>
    <connection from=":n31_8" to="n31_n30" fromLane="0" toLane="1" via=":n31_11_0" dir="r" state="m"/>
    <connection from=":n31_11" to="n31_n30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n31_8" to="n31_n30" fromLane="1" toLane="2" via=":n31_11_1" dir="r" state="m"/>
    <connection from=":n31_11" to="n31_n30" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":n31_10" to="n31_n32" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n32_0" to="n32_n22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n32_0" to="n32_n22" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":n32_2" to="n32_n31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n32_2" to="n32_n31" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n32_4" to="n32_n33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n32_4" to="n32_n33" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n32_6" to="n32_n22" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n32_6" to="n32_n22" fromLane="1" toLane="3" dir="l" state="M"/>
    <connection from=":n32_8" to="n32_n31" fromLane="0" toLane="1" via=":n32_11_0" dir="r" state="m"/>
    <connection from=":n32_11" to="n32_n31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n32_8" to="n32_n31" fromLane="1" toLane="2" via=":n32_11_1" dir="r" state="m"/>
    <connection from=":n32_11" to="n32_n31" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":n32_10" to="n32_n33" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n33.n23_0" to="n33_n23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n33.n23_0" to="n33_n23" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n33.n23_2" to="n33.n23.n32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n33.n23_2" to="n33.n23.n32" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n33.n32_0" to="n33.n32.n23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n33.n32_0" to="n33.n32.n23" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n33.n32_2" to="n33_n32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n33.n32_2" to="n33_n32" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":bn_c0" to=":bn_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bn_c1" to=":bn_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bn_c2" to=":bn_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bn_w0" to=":bn_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":bn_w0" to="bn_n12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n22_bn" to=":bn_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bn_w1" to=":bn_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":bn_w1" to="bn_n22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bn_w2" to=":bn_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="n12_bn" to=":bn_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bs_c0" to=":bs_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bs_c1" to=":bs_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bs_c2" to=":bs_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bs_w0" to=":bs_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="n20_bs" to=":bs_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bs_w1" to=":bs_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":bs_w1" to="bs_n20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n10_bs" to=":bs_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bs_w2" to=":bs_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":bs_w2" to="bs_n10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n00.n01_c0" to=":n00.n01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n00.n01_w0" to="n00.n01.n10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n01_n00" to=":n00.n01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n00.n01_w1" to=":n00.n01_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n00.n01_w1" to="n00_n01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n00.n10.n01" to=":n00.n01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n00.n10_c0" to=":n00.n10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n00.n10_w0" to="n00.n10.n01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n10_n00" to=":n00.n10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n00.n10_w1" to=":n00.n10_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n00.n10_w1" to="n00_n10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n00.n01.n10" to=":n00.n10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_c0" to=":n01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_c1" to=":n01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_c2" to=":n01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_w0" to=":n01_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n01_w0" to="n01_n00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n02_n01" to=":n01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_w1" to=":n01_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n01_w1" to="n01_n02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n11_n01" to=":n01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_w2" to=":n01_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n01_w2" to="n01_n11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n00_n01" to=":n01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_c0" to=":n02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_c1" to=":n02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_c2" to=":n02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_w0" to=":n02_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n02_w0" to="n02_n01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n03_n02" to=":n02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_w1" to=":n02_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n02_w1" to="n02_n03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n12_n02" to=":n02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_w2" to=":n02_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n02_w2" to="n02_n12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n01_n02" to=":n02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03.n02_c0" to=":n03.n02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03.n02_w0" to="n03_n02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n03.n13.n02" to=":n03.n02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03.n02_w1" to=":n03.n02_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n03.n02_w1" to="n03.n02.n13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n02_n03" to=":n03.n02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03.n13_c0" to=":n03.n13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03.n13_w0" to="n03.n13.n02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n13_n03" to=":n03.n13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03.n13_w1" to=":n03.n13_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n03.n13_w1" to="n03_n13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n03.n02.n13" to=":n03.n13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_c0" to=":n10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_c1" to=":n10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_c2" to=":n10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_w0" to=":n10_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n10_w0" to="n10_n00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n11_n10" to=":n10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_w1" to=":n10_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n10_w1" to="n10_n11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bs_n10" to=":n10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_w2" to=":n10_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n10_w2" to="n10_bs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n00_n10" to=":n10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_c0" to=":n11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_c1" to=":n11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_c2" to=":n11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_c3" to=":n11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_w0" to=":n11_c3" fromLane="0" toLane="0" tl="n11" linkIndex="21" dir="s" state="M"/>
    <connection from=":n11_w0" to="n11_n01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n12_n11" to=":n11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_w1" to=":n11_c0" fromLane="0" toLane="0" tl="n11" linkIndex="18" dir="s" state="M"/>
    <connection from=":n11_w1" to="n11_n12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n21_n11" to=":n11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_w2" to=":n11_c1" fromLane="0" toLane="0" tl="n11" linkIndex="19" dir="s" state="M"/>
    <connection from=":n11_w2" to="n11_n21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n10_n11" to=":n11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_w3" to=":n11_c2" fromLane="0" toLane="0" tl="n11" linkIndex="20" dir="s" state="M"/>
    <connection from=":n11_w3" to="n11_n10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n01_n11" to=":n11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_c0" to=":n12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_c1" to=":n12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_c2" to=":n12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_c3" to=":n12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w0" to=":n12_c3" fromLane="0" toLane="0" tl="n12" linkIndex="21" dir="s" state="M"/>
    <connection from=":n12_w0" to="n12_n02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n13_n12" to=":n12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w1" to=":n12_c0" fromLane="0" toLane="0" tl="n12" linkIndex="18" dir="s" state="M"/>
    <connection from=":n12_w1" to="n12_n13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bn_n12" to=":n12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w2" to=":n12_c1" fromLane="0" toLane="0" tl="n12" linkIndex="19" dir="s" state="M"/>
    <connection from=":n12_w2" to="n12_bn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n11_n12" to=":n12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w3" to=":n12_c2" fromLane="0" toLane="0" tl="n12" linkIndex="20" dir="s" state="M"/>
    <connection from=":n12_w3" to="n12_n11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n02_n12" to=":n12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_c0" to=":n13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_c1" to=":n13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_c2" to=":n13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w0" to=":n13_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n13_w0" to="n13_n03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n23_n13" to=":n13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w1" to=":n13_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n13_w1" to="n13_n23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n12_n13" to=":n13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w2" to=":n13_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n13_w2" to="n13_n12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n03_n13" to=":n13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_c0" to=":n20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_c1" to=":n20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_c2" to=":n20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_w0" to=":n20_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n20_w0" to="n20_bs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n21_n20" to=":n20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_w1" to=":n20_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n20_w1" to="n20_n21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n30_n20" to=":n20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_w2" to=":n20_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n20_w2" to="n20_n30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bs_n20" to=":n20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_c0" to=":n21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_c1" to=":n21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_c2" to=":n21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_c3" to=":n21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w0" to=":n21_c3" fromLane="0" toLane="0" tl="n21" linkIndex="21" dir="s" state="M"/>
    <connection from=":n21_w0" to="n21_n11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n22_n21" to=":n21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w1" to=":n21_c0" fromLane="0" toLane="0" tl="n21" linkIndex="18" dir="s" state="M"/>
    <connection from=":n21_w1" to="n21_n22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n31_n21" to=":n21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w2" to=":n21_c1" fromLane="0" toLane="0" tl="n21" linkIndex="19" dir="s" state="M"/>
    <connection from=":n21_w2" to="n21_n31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n20_n21" to=":n21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w3" to=":n21_c2" fromLane="0" toLane="0" tl="n21" linkIndex="20" dir="s" state="M"/>
    <connection from=":n21_w3" to="n21_n20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n11_n21" to=":n21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c0" to=":n22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c1" to=":n22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c2" to=":n22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c3" to=":n22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w0" to=":n22_c3" fromLane="0" toLane="0" tl="n22" linkIndex="21" dir="s" state="M"/>
    <connection from=":n22_w0" to="n22_bn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n23_n22" to=":n22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w1" to=":n22_c0" fromLane="0" toLane="0" tl="n22" linkIndex="18" dir="s" state="M"/>
    <connection from=":n22_w1" to="n22_n23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32_n22" to=":n22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w2" to=":n22_c1" fromLane="0" toLane="0" tl="n22" linkIndex="19" dir="s" state="M"/>
    <connection from=":n22_w2" to="n22_n32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n21_n22" to=":n22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w3" to=":n22_c2" fromLane="0" toLane="0" tl="n22" linkIndex="20" dir="s" state="M"/>
    <connection from=":n22_w3" to="n22_n21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bn_n22" to=":n22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c0" to=":n23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c1" to=":n23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c2" to=":n23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w0" to=":n23_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n23_w0" to="n23_n13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n33_n23" to=":n23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w1" to=":n23_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n23_w1" to="n23_n33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n22_n23" to=":n23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w2" to=":n23_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n23_w2" to="n23_n22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n13_n23" to=":n23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30.n20_c0" to=":n30.n20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30.n20_w0" to="n30_n20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n30.n31.n20" to=":n30.n20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30.n20_w1" to=":n30.n20_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n30.n20_w1" to="n30.n20.n31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n20_n30" to=":n30.n20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30.n31_c0" to=":n30.n31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30.n31_w0" to="n30.n31.n20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n31_n30" to=":n30.n31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30.n31_w1" to=":n30.n31_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n30.n31_w1" to="n30_n31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n30.n20.n31" to=":n30.n31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_c0" to=":n31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_c1" to=":n31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_c2" to=":n31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_w0" to=":n31_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n31_w0" to="n31_n21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32_n31" to=":n31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_w1" to=":n31_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n31_w1" to="n31_n32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n30_n31" to=":n31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_w2" to=":n31_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n31_w2" to="n31_n30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n21_n31" to=":n31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_c0" to=":n32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_c1" to=":n32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_c2" to=":n32_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_w0" to=":n32_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n32_w0" to="n32_n22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n33_n32" to=":n32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_w1" to=":n32_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n32_w1" to="n32_n33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n31_n32" to=":n32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_w2" to=":n32_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n32_w2" to="n32_n31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n22_n32" to=":n32_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33.n23_c0" to=":n33.n23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33.n23_w0" to="n33_n23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n33.n32.n23" to=":n33.n23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33.n23_w1" to=":n33.n23_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n33.n23_w1" to="n33.n23.n32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n23_n33" to=":n33.n23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33.n32_c0" to=":n33.n32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33.n32_w0" to="n33.n32.n23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32_n33" to=":n33.n32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33.n32_w1" to=":n33.n32_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n33.n32_w1" to="n33_n32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n33.n23.n32" to=":n33.n32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
