<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,330.00,330.00" origBoundary="0.00,0.00,330.00,330.00" projParameter="!"/>

    <edge id=":bn_0" function="internal">
        <lane id=":bn_0_0" index="0" disallow="pedestrian" speed="11.11" length="21.00" width="3.50" shape="175.50,228.75 154.50,228.75"/>
        <lane id=":bn_0_1" index="1" disallow="pedestrian" speed="11.11" length="21.00" width="3.50" shape="175.50,225.25 154.50,225.25"/>
        <lane id=":bn_0_2" index="2" disallow="pedestrian" speed="11.11" length="21.00" width="3.50" shape="175.50,221.75 154.50,221.75"/>
    </edge>
    <edge id=":bn_3" function="internal">
        <lane id=":bn_3_0" index="0" disallow="pedestrian" speed="9.72" length="3.64" width="3.50" shape="175.50,221.75 171.96,220.87"/>
    </edge>
    <edge id=":bn_11" function="internal">
        <lane id=":bn_11_0" index="0" disallow="pedestrian" speed="9.72" length="23.76" width="3.50" shape="171.96,220.87 170.14,220.42 166.31,216.44 164.02,209.80 163.25,200.50"/>
    </edge>
    <edge id=":bn_4" function="internal">
        <lane id=":bn_4_0" index="0" disallow="pedestrian" speed="8.43" length="15.76" width="3.50" shape="166.75,200.50 167.30,205.20 168.94,208.56 171.67,210.58 175.50,211.25"/>
    </edge>
    <edge id=":bn_5" function="internal">
        <lane id=":bn_5_0" index="0" disallow="pedestrian" speed="9.72" length="30.52" width="3.50" shape="166.75,200.50 165.98,211.33 163.69,219.06 159.86,223.70 154.50,225.25"/>
        <lane id=":bn_5_1" index="1" disallow="pedestrian" speed="9.72" length="27.40" width="3.50" shape="166.75,200.50 165.98,209.80 163.69,216.44 159.86,220.42 154.50,221.75"/>
    </edge>
    <edge id=":bn_7" function="internal">
        <lane id=":bn_7_0" index="0" disallow="pedestrian" speed="8.43" length="11.75" width="3.50" shape="154.50,211.25 158.33,210.58 161.06,208.56 162.70,205.20 162.79,204.48"/>
    </edge>
    <edge id=":bn_8" function="internal">
        <lane id=":bn_8_0" index="0" disallow="pedestrian" speed="11.11" length="21.00" width="3.50" shape="154.50,211.25 175.50,211.25"/>
        <lane id=":bn_8_1" index="1" disallow="pedestrian" speed="11.11" length="21.00" width="3.50" shape="154.50,214.75 175.50,214.75"/>
        <lane id=":bn_8_2" index="2" disallow="pedestrian" speed="11.11" length="21.00" width="3.50" shape="154.50,218.25 175.50,218.25"/>
    </edge>
    <edge id=":bn_12" function="internal">
        <lane id=":bn_12_0" index="0" disallow="pedestrian" speed="8.43" length="4.01" width="3.50" shape="162.79,204.48 163.25,200.50"/>
    </edge>
    <edge id=":bn_c0" function="crossing" crossingEdges="bn_n22 n22_bn">
        <lane id=":bn_c0_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="173.50,209.50 173.50,230.50" outlineShape="175.50,209.40 175.50,230.60 171.50,230.50 171.50,208.40 171.61,208.50 173.36,209.25"/>
    </edge>
    <edge id=":bn_c1" function="crossing" crossingEdges="bn_bs bs_bn">
        <lane id=":bn_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="161.50,202.48,-0.27 168.50,202.48,-0.27" outlineShape="161.40,200.48,-0.27 168.60,200.48,-0.27 168.69,203.25 169.01,204.47 169.01,204.48,-0.27 160.99,204.48,-0.27 160.99,204.49 161.31,203.25"/>
    </edge>
    <edge id=":bn_c2" function="crossing" crossingEdges="bn_n12 n12_bn">
        <lane id=":bn_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="156.50,230.50 156.50,209.50" outlineShape="154.50,230.60 154.50,209.40 156.64,209.25 158.39,208.50 158.50,208.40 158.50,230.50"/>
    </edge>
    <edge id=":bn_w0" function="walkingarea">
        <lane id=":bn_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.42" width="4.00" shape="158.50,230.50 154.50,230.50 154.50,232.50 175.50,232.50 175.50,230.50 171.50,230.50"/>
    </edge>
    <edge id=":bn_w1" function="walkingarea">
        <lane id=":bn_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="175.50,209.50 175.50,207.50 168.50,200.48,-0.27 168.69,203.25 169.28,205.50 170.25,207.25 171.61,208.50 173.36,209.25"/>
    </edge>
    <edge id=":bn_w2" function="walkingarea">
        <lane id=":bn_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="161.50,200.48,-0.27 154.50,207.50 154.50,209.50 156.64,209.25 158.39,208.50 159.75,207.25 160.72,205.50 161.31,203.25"/>
    </edge>
    <edge id=":bs_0" function="internal">
        <lane id=":bs_0_0" index="0" disallow="pedestrian" speed="8.43" length="15.76" width="3.50" shape="163.25,16.00 162.70,11.30 161.06,7.94 158.33,5.92 154.50,5.25"/>
    </edge>
    <edge id=":bs_1" function="internal">
        <lane id=":bs_1_0" index="0" disallow="pedestrian" speed="9.72" length="24.35" width="3.50" shape="163.25,16.00 164.02,8.23 166.31,2.69 170.14,-0.64 175.50,-1.75"/>
    </edge>
    <edge id=":bs_2" function="internal">
        <lane id=":bs_2_0" index="0" disallow="pedestrian" speed="8.43" length="11.75" width="3.50" shape="175.50,5.25 171.67,5.92 168.94,7.94 167.30,11.30 167.21,12.02"/>
    </edge>
    <edge id=":bs_3" function="internal">
        <lane id=":bs_3_0" index="0" disallow="pedestrian" speed="11.11" length="21.00" width="3.50" shape="175.50,5.25 154.50,5.25"/>
        <lane id=":bs_3_1" index="1" disallow="pedestrian" speed="11.11" length="21.00" width="3.50" shape="175.50,1.75 154.50,1.75"/>
    </edge>
    <edge id=":bs_8" function="internal">
        <lane id=":bs_8_0" index="0" disallow="pedestrian" speed="8.43" length="4.01" width="3.50" shape="167.21,12.02 166.75,16.00"/>
    </edge>
    <edge id=":bs_5" function="internal">
        <lane id=":bs_5_0" index="0" disallow="pedestrian" speed="11.11" length="21.00" width="3.50" shape="154.50,-5.25 175.50,-5.25"/>
        <lane id=":bs_5_1" index="1" disallow="pedestrian" speed="11.11" length="21.00" width="3.50" shape="154.50,-1.75 175.50,-1.75"/>
    </edge>
    <edge id=":bs_7" function="internal">
        <lane id=":bs_7_0" index="0" disallow="pedestrian" speed="9.72" length="4.29" width="3.50" shape="154.50,-1.75 158.70,-0.88"/>
    </edge>
    <edge id=":bs_9" function="internal">
        <lane id=":bs_9_0" index="0" disallow="pedestrian" speed="9.72" length="20.07" width="3.50" shape="158.70,-0.88 159.86,-0.64 163.69,2.69 165.98,8.23 166.75,16.00"/>
    </edge>
    <edge id=":bs_c0" function="crossing" crossingEdges="bs_bn bn_bs">
        <lane id=":bs_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="168.50,14.02,-0.26 161.50,14.02,-0.26" outlineShape="168.60,16.02,-0.26 161.40,16.02,-0.26 161.31,13.25 160.99,12.03 160.99,12.02,-0.26 169.01,12.02,-0.26 169.02,12.01 168.69,13.25"/>
    </edge>
    <edge id=":bs_c1" function="crossing" crossingEdges="bs_n20 n20_bs">
        <lane id=":bs_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="173.50,-7.00 173.50,7.00" outlineShape="175.50,-7.10 175.50,7.10 173.36,7.25 171.61,8.00 171.50,8.10 171.50,-7.00"/>
    </edge>
    <edge id=":bs_c2" function="crossing" crossingEdges="bs_n10 n10_bs">
        <lane id=":bs_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="156.50,7.00 156.50,-7.00" outlineShape="154.50,7.10 154.50,-7.10 158.50,-7.00 158.50,8.10 158.39,8.00 156.64,7.25"/>
    </edge>
    <edge id=":bs_w0" function="walkingarea">
        <lane id=":bs_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="168.50,16.02,-0.26 175.50,9.00 175.50,7.00 173.36,7.25 171.61,8.00 170.25,9.25 169.28,11.00 168.69,13.25"/>
    </edge>
    <edge id=":bs_w1" function="walkingarea">
        <lane id=":bs_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.42" width="4.00" shape="171.50,-7.00 175.50,-7.00 175.50,-9.00 154.50,-9.00 154.50,-7.00 158.50,-7.00"/>
    </edge>
    <edge id=":bs_w2" function="walkingarea">
        <lane id=":bs_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="154.50,7.00 154.50,9.00 161.50,16.02,-0.26 161.31,13.25 160.72,11.00 159.75,9.25 158.39,8.00 156.64,7.25"/>
    </edge>
    <edge id=":n00_0" function="internal">
        <lane id=":n00_0_0" index="0" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="-5.25,9.00 -4.36,2.77 -1.69,-1.69 2.77,-4.36 9.00,-5.25"/>
        <lane id=":n00_0_1" index="1" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="-1.75,9.00 -1.08,4.30 0.94,0.94 4.30,-1.08 9.00,-1.75"/>
    </edge>
    <edge id=":n00_2" function="internal">
        <lane id=":n00_2_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="9.00,5.25 7.36,5.48 6.19,6.19 5.48,7.36 5.25,9.00"/>
        <lane id=":n00_2_1" index="1" disallow="pedestrian" speed="7.34" length="7.52" width="3.50" shape="9.00,1.75 5.83,2.20 3.56,3.56 2.70,5.00"/>
    </edge>
    <edge id=":n00_4" function="internal">
        <lane id=":n00_4_0" index="0" disallow="pedestrian" speed="7.34" length="4.17" width="3.50" shape="2.70,5.00 2.20,5.83 1.75,9.00"/>
    </edge>
    <edge id=":n00_c0" function="crossing" crossingEdges="n00_n01 n01_n00">
        <lane id=":n00_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="7.00,7.00 -7.00,7.00" outlineShape="7.00,9.00 -7.10,9.00 -8.64,5.00 -9.00,9.00 -7.00,9.00 -7.00,5.00 7.00,5.00 9.00,7.00 8.39,7.06 7.89,7.22 7.50,7.50 7.22,7.89 7.06,8.39"/>
    </edge>
    <edge id=":n00_w0" function="walkingarea">
        <lane id=":n00_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.07" width="4.00" shape="9.00,-7.00 9.00,-9.00 3.50,-8.50 -1.00,-7.00 -4.50,-4.50 -7.00,-1.00 -8.50,3.50 -9.00,9.00 -7.00,9.00 -6.56,4.11 -5.22,0.11 -3.00,-3.00 0.11,-5.22 4.11,-6.56"/>
    </edge>
    <edge id=":n00_w1" function="walkingarea">
        <lane id=":n00_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="7.00,9.00 9.00,9.00 9.00,7.00 8.39,7.06 7.89,7.22 7.50,7.50 7.22,7.89 7.06,8.39"/>
    </edge>
    <edge id=":n01_0" function="internal">
        <lane id=":n01_0_0" index="0" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="-5.25,129.50 -5.25,90.50"/>
        <lane id=":n01_0_1" index="1" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="-1.75,129.50 -1.75,90.50"/>
    </edge>
    <edge id=":n01_2" function="internal">
        <lane id=":n01_2_0" index="0" disallow="pedestrian" speed="11.11" length="34.46" width="3.50" shape="-1.75,129.50 -0.64,118.67 2.69,110.94 8.23,106.30 16.00,104.75"/>
        <lane id=":n01_2_1" index="1" disallow="pedestrian" speed="11.11" length="31.50" width="3.50" shape="-1.75,129.50 -0.64,120.20 2.69,113.56 8.23,109.58 16.00,108.25"/>
    </edge>
    <edge id=":n01_4" function="internal">
        <lane id=":n01_4_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="16.00,118.75 11.30,119.42 7.94,121.44 5.92,124.80 5.82,125.50"/>
        <lane id=":n01_4_1" index="1" disallow="pedestrian" speed="10.07" length="18.94" width="3.50" shape="16.00,115.25 9.77,116.14 5.31,118.81 2.64,123.27 2.32,125.50"/>
    </edge>
    <edge id=":n01_6" function="internal">
        <lane id=":n01_6_0" index="0" disallow="pedestrian" speed="11.11" length="31.50" width="3.50" shape="16.00,111.75 8.23,110.42 2.69,106.44 -0.64,99.80 -1.75,90.50"/>
    </edge>
    <edge id=":n01_11" function="internal">
        <lane id=":n01_11_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="5.82,125.50 5.25,129.50"/>
        <lane id=":n01_11_1" index="1" disallow="pedestrian" speed="10.07" length="4.04" width="3.50" shape="2.32,125.50 1.75,129.50"/>
    </edge>
    <edge id=":n01_7" function="internal">
        <lane id=":n01_7_0" index="0" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="5.25,90.50 5.92,95.20 7.94,98.56 11.30,100.58 16.00,101.25"/>
        <lane id=":n01_7_1" index="1" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="1.75,90.50 2.64,96.73 5.31,101.19 9.77,103.86 16.00,104.75"/>
    </edge>
    <edge id=":n01_9" function="internal">
        <lane id=":n01_9_0" index="0" disallow="pedestrian" speed="11.11" length="39.09" width="3.50" shape="1.75,90.50 2.30,100.81 3.50,110.00 4.70,119.19 5.25,129.50"/>
        <lane id=":n01_9_1" index="1" disallow="pedestrian" speed="11.11" length="39.09" width="3.50" shape="1.75,90.50 1.75,129.50"/>
    </edge>
    <edge id=":n01_c0" function="crossing" crossingEdges="n01_n02 n02_n01">
        <lane id=":n01_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="7.00,127.50 -7.00,127.50" outlineShape="7.10,129.50 -7.10,129.50 -7.00,125.50 7.67,125.50 7.25,126.75"/>
    </edge>
    <edge id=":n01_c1" function="crossing" crossingEdges="n01_n11 n11_n01">
        <lane id=":n01_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="14.00,99.50 14.00,120.50" outlineShape="16.00,99.40 16.00,120.60 13.25,120.75 12.00,121.17 12.00,98.83 13.25,99.25"/>
    </edge>
    <edge id=":n01_c2" function="crossing" crossingEdges="n01_n00 n00_n01">
        <lane id=":n01_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="-7.00,92.50 7.00,92.50" outlineShape="-7.10,90.50 7.10,90.50 7.25,93.25 7.67,94.50 -7.00,94.50"/>
    </edge>
    <edge id=":n01_w0" function="walkingarea">
        <lane id=":n01_w0_0" index="0" allow="pedestrian" speed="2.78" length="25.42" width="4.00" shape="-7.00,94.50 -7.00,90.50 -9.00,90.50 -9.00,129.50 -7.00,129.50 -7.00,125.50"/>
    </edge>
    <edge id=":n01_w1" function="walkingarea">
        <lane id=":n01_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="7.00,129.50 9.00,129.50 16.00,122.50 16.00,120.50 13.25,120.75 11.00,121.50 9.25,122.75 8.00,124.50 7.25,126.75"/>
    </edge>
    <edge id=":n01_w2" function="walkingarea">
        <lane id=":n01_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="16.00,99.50 16.00,97.50 9.00,90.50 7.00,90.50 7.25,93.25 8.00,95.50 9.25,97.25 11.00,98.50 13.25,99.25"/>
    </edge>
    <edge id=":n02_0" function="internal">
        <lane id=":n02_0_0" index="0" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="-5.25,239.50 -5.25,200.50"/>
        <lane id=":n02_0_1" index="1" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="-1.75,239.50 -1.75,200.50"/>
    </edge>
    <edge id=":n02_2" function="internal">
        <lane id=":n02_2_0" index="0" disallow="pedestrian" speed="11.11" length="34.46" width="3.50" shape="-1.75,239.50 -0.64,228.67 2.69,220.94 8.23,216.30 16.00,214.75"/>
        <lane id=":n02_2_1" index="1" disallow="pedestrian" speed="11.11" length="31.50" width="3.50" shape="-1.75,239.50 -0.64,230.20 2.69,223.56 8.23,219.58 16.00,218.25"/>
    </edge>
    <edge id=":n02_4" function="internal">
        <lane id=":n02_4_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="16.00,228.75 11.30,229.42 7.94,231.44 5.92,234.80 5.82,235.50"/>
        <lane id=":n02_4_1" index="1" disallow="pedestrian" speed="10.07" length="18.94" width="3.50" shape="16.00,225.25 9.77,226.14 5.31,228.81 2.64,233.27 2.32,235.50"/>
    </edge>
    <edge id=":n02_6" function="internal">
        <lane id=":n02_6_0" index="0" disallow="pedestrian" speed="11.11" length="31.50" width="3.50" shape="16.00,221.75 8.23,220.42 2.69,216.44 -0.64,209.80 -1.75,200.50"/>
    </edge>
    <edge id=":n02_11" function="internal">
        <lane id=":n02_11_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="5.82,235.50 5.25,239.50"/>
        <lane id=":n02_11_1" index="1" disallow="pedestrian" speed="10.07" length="4.04" width="3.50" shape="2.32,235.50 1.75,239.50"/>
    </edge>
    <edge id=":n02_7" function="internal">
        <lane id=":n02_7_0" index="0" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="5.25,200.50 5.92,205.20 7.94,208.56 11.30,210.58 16.00,211.25"/>
        <lane id=":n02_7_1" index="1" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="1.75,200.50 2.64,206.73 5.31,211.19 9.77,213.86 16.00,214.75"/>
    </edge>
    <edge id=":n02_9" function="internal">
        <lane id=":n02_9_0" index="0" disallow="pedestrian" speed="11.11" length="39.09" width="3.50" shape="1.75,200.50 2.30,210.81 3.50,220.00 4.70,229.19 5.25,239.50"/>
        <lane id=":n02_9_1" index="1" disallow="pedestrian" speed="11.11" length="39.09" width="3.50" shape="1.75,200.50 1.75,239.50"/>
    </edge>
    <edge id=":n02_c0" function="crossing" crossingEdges="n02_n03 n03_n02">
        <lane id=":n02_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="7.00,237.50 -7.00,237.50" outlineShape="7.10,239.50 -7.10,239.50 -7.00,235.50 7.67,235.50 7.25,236.75"/>
    </edge>
    <edge id=":n02_c1" function="crossing" crossingEdges="n02_n12 n12_n02">
        <lane id=":n02_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="14.00,209.50 14.00,230.50" outlineShape="16.00,209.40 16.00,230.60 13.25,230.75 12.00,231.17 12.00,208.83 13.25,209.25"/>
    </edge>
    <edge id=":n02_c2" function="crossing" crossingEdges="n02_n01 n01_n02">
        <lane id=":n02_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="-7.00,202.50 7.00,202.50" outlineShape="-7.10,200.50 7.00,200.50 7.25,203.25 7.67,204.50 -7.00,204.50"/>
    </edge>
    <edge id=":n02_w0" function="walkingarea">
        <lane id=":n02_w0_0" index="0" allow="pedestrian" speed="2.78" length="25.42" width="4.00" shape="-7.00,204.50 -7.00,200.50 -9.00,200.50 -9.00,239.50 -7.00,239.50 -7.00,235.50"/>
    </edge>
    <edge id=":n02_w1" function="walkingarea">
        <lane id=":n02_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="7.00,239.50 9.00,239.50 16.00,232.50 16.00,230.50 13.25,230.75 11.00,231.50 9.25,232.75 8.00,234.50 7.25,236.75"/>
    </edge>
    <edge id=":n02_w2" function="walkingarea">
        <lane id=":n02_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="16.00,209.50 16.00,207.50 9.00,200.50 7.00,200.50 7.25,203.25 8.00,205.50 9.25,207.25 11.00,208.50 13.25,209.25"/>
    </edge>
    <edge id=":n03_0" function="internal">
        <lane id=":n03_0_0" index="0" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="9.00,335.25 2.77,334.36 -1.69,331.69 -4.36,327.23 -5.25,321.00"/>
        <lane id=":n03_0_1" index="1" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="9.00,331.75 4.30,331.08 0.94,329.06 -1.08,325.70 -1.75,321.00"/>
    </edge>
    <edge id=":n03_2" function="internal">
        <lane id=":n03_2_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="5.25,321.00 5.48,322.64 6.19,323.81 7.36,324.52 9.00,324.75"/>
        <lane id=":n03_2_1" index="1" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="1.75,321.00 2.20,324.17 3.56,326.44 5.83,327.80 9.00,328.25"/>
    </edge>
    <edge id=":n03_c0" function="crossing" crossingEdges="n03_n13 n13_n03">
        <lane id=":n03_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="7.00,323.00 7.00,337.00" outlineShape="9.00,323.00 9.00,337.00 5.00,338.64 9.00,339.00 9.00,337.00 5.00,337.00 5.00,323.00 7.00,321.00 7.06,321.61 7.22,322.11 7.50,322.50 7.89,322.78 8.39,322.94"/>
    </edge>
    <edge id=":n03_w0" function="walkingarea">
        <lane id=":n03_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.07" width="4.00" shape="-7.00,321.00 -9.00,321.00 -8.50,326.50 -7.00,331.00 -4.50,334.50 -1.00,337.00 3.50,338.50 9.00,339.00 9.00,337.00 4.11,336.56 0.11,335.22 -3.00,333.00 -5.22,329.89 -6.56,325.89"/>
    </edge>
    <edge id=":n03_w1" function="walkingarea">
        <lane id=":n03_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="9.00,323.00 9.00,321.00 7.00,321.00 7.06,321.61 7.22,322.11 7.50,322.50 7.89,322.78 8.39,322.94"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="104.75,16.00 104.08,11.30 102.06,7.94 98.70,5.92 94.00,5.25"/>
    </edge>
    <edge id=":n10_1" function="internal">
        <lane id=":n10_1_0" index="0" disallow="pedestrian" speed="11.11" length="28.63" width="3.50" shape="108.25,16.00 109.36,8.23 112.69,2.69 118.23,-0.64 126.00,-1.75"/>
    </edge>
    <edge id=":n10_2" function="internal">
        <lane id=":n10_2_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="126.00,5.25 121.30,5.92 117.94,7.94 115.92,11.30 115.82,12.00"/>
    </edge>
    <edge id=":n10_3" function="internal">
        <lane id=":n10_3_0" index="0" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="126.00,5.25 94.00,5.25"/>
        <lane id=":n10_3_1" index="1" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="126.00,1.75 94.00,1.75"/>
    </edge>
    <edge id=":n10_8" function="internal">
        <lane id=":n10_8_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="115.82,12.00 115.25,16.00"/>
    </edge>
    <edge id=":n10_5" function="internal">
        <lane id=":n10_5_0" index="0" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="94.00,-5.25 126.00,-5.25"/>
        <lane id=":n10_5_1" index="1" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="94.00,-1.75 126.00,-1.75"/>
    </edge>
    <edge id=":n10_7" function="internal">
        <lane id=":n10_7_0" index="0" disallow="pedestrian" speed="11.11" length="6.07" width="3.50" shape="94.00,-1.75 100.01,-0.89"/>
    </edge>
    <edge id=":n10_9" function="internal">
        <lane id=":n10_9_0" index="0" disallow="pedestrian" speed="11.11" length="22.55" width="3.50" shape="100.01,-0.89 101.77,-0.64 107.31,2.69 110.64,8.23 111.75,16.00"/>
    </edge>
    <edge id=":n10_c0" function="crossing" crossingEdges="n10_n11 n11_n10">
        <lane id=":n10_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="117.00,14.00 103.00,14.00" outlineShape="117.10,16.00 102.90,16.00 102.75,13.25 102.33,12.00 117.67,12.00 117.25,13.25"/>
    </edge>
    <edge id=":n10_c1" function="crossing" crossingEdges="n10_bs bs_n10">
        <lane id=":n10_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="124.00,-7.00 124.00,7.00" outlineShape="126.00,-7.10 126.00,7.10 123.25,7.25 122.00,7.67 122.00,-7.00"/>
    </edge>
    <edge id=":n10_c2" function="crossing" crossingEdges="n10_n00 n00_n10">
        <lane id=":n10_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="96.00,7.00 96.00,-7.00" outlineShape="94.00,7.10 94.00,-7.10 98.00,-7.00 98.00,7.67 96.75,7.25"/>
    </edge>
    <edge id=":n10_w0" function="walkingarea">
        <lane id=":n10_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="94.00,7.00 94.00,9.00 101.00,16.00 103.00,16.00 102.75,13.25 102.00,11.00 100.75,9.25 99.00,8.00 96.75,7.25"/>
    </edge>
    <edge id=":n10_w1" function="walkingarea">
        <lane id=":n10_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="117.00,16.00 119.00,16.00 126.00,9.00 126.00,7.00 123.25,7.25 121.00,8.00 119.25,9.25 118.00,11.00 117.25,13.25"/>
    </edge>
    <edge id=":n10_w2" function="walkingarea">
        <lane id=":n10_w2_0" index="0" allow="pedestrian" speed="2.78" length="20.75" width="4.00" shape="122.00,-7.00 126.00,-7.00 126.00,-9.00 94.00,-9.00 94.00,-7.00 98.00,-7.00"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="104.75,129.50 104.08,124.80 102.06,121.44 98.70,119.42 98.00,119.32"/>
    </edge>
    <edge id=":n11_1" function="internal">
        <lane id=":n11_1_0" index="0" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="104.75,129.50 104.75,90.50"/>
        <lane id=":n11_1_1" index="1" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="108.25,129.50 108.25,90.50"/>
    </edge>
    <edge id=":n11_3" function="internal">
        <lane id=":n11_3_0" index="0" disallow="pedestrian" speed="11.11" length="7.23" width="3.50" shape="108.25,129.50 109.11,122.32"/>
    </edge>
    <edge id=":n11_18" function="internal">
        <lane id=":n11_18_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="98.00,119.32 94.00,118.75"/>
    </edge>
    <edge id=":n11_19" function="internal">
        <lane id=":n11_19_0" index="0" disallow="pedestrian" speed="11.11" length="24.27" width="3.50" shape="109.11,122.32 109.36,120.20 112.69,113.56 118.23,109.58 126.00,108.25"/>
    </edge>
    <edge id=":n11_4" function="internal">
        <lane id=":n11_4_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="126.00,118.75 121.30,119.42 117.94,121.44 115.92,124.80 115.82,125.50"/>
    </edge>
    <edge id=":n11_5" function="internal">
        <lane id=":n11_5_0" index="0" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="126.00,118.75 94.00,118.75"/>
        <lane id=":n11_5_1" index="1" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="126.00,115.25 94.00,115.25"/>
        <lane id=":n11_5_2" index="2" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="126.00,111.75 94.00,111.75"/>
    </edge>
    <edge id=":n11_8" function="internal">
        <lane id=":n11_8_0" index="0" disallow="pedestrian" speed="11.11" length="5.12" width="3.50" shape="126.00,111.75 120.95,110.89"/>
    </edge>
    <edge id=":n11_20" function="internal">
        <lane id=":n11_20_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="115.82,125.50 115.25,129.50"/>
    </edge>
    <edge id=":n11_21" function="internal">
        <lane id=":n11_21_0" index="0" disallow="pedestrian" speed="11.11" length="26.38" width="3.50" shape="120.95,110.89 118.23,110.42 112.69,106.44 109.36,99.80 108.25,90.50"/>
    </edge>
    <edge id=":n11_9" function="internal">
        <lane id=":n11_9_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="115.25,90.50 115.92,95.20 117.94,98.56 121.30,100.58 122.00,100.68"/>
    </edge>
    <edge id=":n11_10" function="internal">
        <lane id=":n11_10_0" index="0" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="115.25,90.50 115.25,129.50"/>
        <lane id=":n11_10_1" index="1" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="111.75,90.50 111.75,129.50"/>
    </edge>
    <edge id=":n11_12" function="internal">
        <lane id=":n11_12_0" index="0" disallow="pedestrian" speed="11.11" length="7.23" width="3.50" shape="111.75,90.50 110.89,97.68"/>
    </edge>
    <edge id=":n11_22" function="internal">
        <lane id=":n11_22_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="122.00,100.68 126.00,101.25"/>
    </edge>
    <edge id=":n11_23" function="internal">
        <lane id=":n11_23_0" index="0" disallow="pedestrian" speed="11.11" length="24.27" width="3.50" shape="110.89,97.68 110.64,99.80 107.31,106.44 101.77,110.42 94.00,111.75"/>
    </edge>
    <edge id=":n11_13" function="internal">
        <lane id=":n11_13_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="94.00,101.25 98.70,100.58 102.06,98.56 104.08,95.20 104.18,94.50"/>
    </edge>
    <edge id=":n11_14" function="internal">
        <lane id=":n11_14_0" index="0" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="94.00,101.25 126.00,101.25"/>
        <lane id=":n11_14_1" index="1" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="94.00,104.75 126.00,104.75"/>
        <lane id=":n11_14_2" index="2" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="94.00,108.25 126.00,108.25"/>
    </edge>
    <edge id=":n11_17" function="internal">
        <lane id=":n11_17_0" index="0" disallow="pedestrian" speed="11.11" length="5.12" width="3.50" shape="94.00,108.25 99.05,109.11"/>
    </edge>
    <edge id=":n11_24" function="internal">
        <lane id=":n11_24_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="104.18,94.50 104.75,90.50"/>
    </edge>
    <edge id=":n11_25" function="internal">
        <lane id=":n11_25_0" index="0" disallow="pedestrian" speed="11.11" length="26.38" width="3.50" shape="99.05,109.11 101.77,109.58 107.31,113.56 110.64,120.20 111.75,129.50"/>
    </edge>
    <edge id=":n11_c0" function="crossing" crossingEdges="n11_n12 n12_n11">
        <lane id=":n11_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="117.00,127.50 103.00,127.50" outlineShape="117.10,129.50 102.90,129.50 102.75,126.75 102.33,125.50 117.67,125.50 117.25,126.75"/>
    </edge>
    <edge id=":n11_c1" function="crossing" crossingEdges="n11_n21 n21_n11">
        <lane id=":n11_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="124.00,99.50 124.00,120.50" outlineShape="126.00,99.40 126.00,120.60 123.25,120.75 122.00,121.17 122.00,98.83 123.25,99.25"/>
    </edge>
    <edge id=":n11_c2" function="crossing" crossingEdges="n11_n10 n10_n11">
        <lane id=":n11_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="103.00,92.50 117.00,92.50" outlineShape="102.90,90.50 117.10,90.50 117.25,93.25 117.67,94.50 102.33,94.50 102.75,93.25"/>
    </edge>
    <edge id=":n11_c3" function="crossing" crossingEdges="n11_n01 n01_n11">
        <lane id=":n11_c3_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="96.00,120.50 96.00,99.50" outlineShape="94.00,120.60 94.00,99.40 96.75,99.25 98.00,98.83 98.00,121.17 96.75,120.75"/>
    </edge>
    <edge id=":n11_w0" function="walkingarea">
        <lane id=":n11_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="94.00,120.50 94.00,122.50 101.00,129.50 103.00,129.50 102.75,126.75 102.00,124.50 100.75,122.75 99.00,121.50 96.75,120.75"/>
    </edge>
    <edge id=":n11_w1" function="walkingarea">
        <lane id=":n11_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="117.00,129.50 119.00,129.50 126.00,122.50 126.00,120.50 123.25,120.75 121.00,121.50 119.25,122.75 118.00,124.50 117.25,126.75"/>
    </edge>
    <edge id=":n11_w2" function="walkingarea">
        <lane id=":n11_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="126.00,99.50 126.00,97.50 119.00,90.50 117.00,90.50 117.25,93.25 118.00,95.50 119.25,97.25 121.00,98.50 123.25,99.25"/>
    </edge>
    <edge id=":n11_w3" function="walkingarea">
        <lane id=":n11_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="103.00,90.50 101.00,90.50 94.00,97.50 94.00,99.50 96.75,99.25 99.00,98.50 100.75,97.25 102.00,95.50 102.75,93.25"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="104.75,239.50 104.08,234.80 102.06,231.44 98.70,229.42 98.00,229.32"/>
    </edge>
    <edge id=":n12_1" function="internal">
        <lane id=":n12_1_0" index="0" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="104.75,239.50 104.75,200.50"/>
        <lane id=":n12_1_1" index="1" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="108.25,239.50 108.25,200.50"/>
    </edge>
    <edge id=":n12_3" function="internal">
        <lane id=":n12_3_0" index="0" disallow="pedestrian" speed="11.11" length="7.23" width="3.50" shape="108.25,239.50 109.11,232.32"/>
    </edge>
    <edge id=":n12_18" function="internal">
        <lane id=":n12_18_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="98.00,229.32 94.00,228.75"/>
    </edge>
    <edge id=":n12_19" function="internal">
        <lane id=":n12_19_0" index="0" disallow="pedestrian" speed="11.11" length="24.27" width="3.50" shape="109.11,232.32 109.36,230.20 112.69,223.56 118.23,219.58 126.00,218.25"/>
    </edge>
    <edge id=":n12_4" function="internal">
        <lane id=":n12_4_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="126.00,228.75 121.30,229.42 117.94,231.44 115.92,234.80 115.82,235.50"/>
    </edge>
    <edge id=":n12_5" function="internal">
        <lane id=":n12_5_0" index="0" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="126.00,228.75 94.00,228.75"/>
        <lane id=":n12_5_1" index="1" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="126.00,225.25 94.00,225.25"/>
        <lane id=":n12_5_2" index="2" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="126.00,221.75 94.00,221.75"/>
    </edge>
    <edge id=":n12_8" function="internal">
        <lane id=":n12_8_0" index="0" disallow="pedestrian" speed="11.11" length="5.12" width="3.50" shape="126.00,221.75 120.95,220.89"/>
    </edge>
    <edge id=":n12_20" function="internal">
        <lane id=":n12_20_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="115.82,235.50 115.25,239.50"/>
    </edge>
    <edge id=":n12_21" function="internal">
        <lane id=":n12_21_0" index="0" disallow="pedestrian" speed="11.11" length="26.38" width="3.50" shape="120.95,220.89 118.23,220.42 112.69,216.44 109.36,209.80 108.25,200.50"/>
    </edge>
    <edge id=":n12_9" function="internal">
        <lane id=":n12_9_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="115.25,200.50 115.92,205.20 117.94,208.56 121.30,210.58 122.00,210.68"/>
    </edge>
    <edge id=":n12_10" function="internal">
        <lane id=":n12_10_0" index="0" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="115.25,200.50 115.25,239.50"/>
        <lane id=":n12_10_1" index="1" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="111.75,200.50 111.75,239.50"/>
    </edge>
    <edge id=":n12_12" function="internal">
        <lane id=":n12_12_0" index="0" disallow="pedestrian" speed="11.11" length="7.23" width="3.50" shape="111.75,200.50 110.89,207.68"/>
    </edge>
    <edge id=":n12_22" function="internal">
        <lane id=":n12_22_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="122.00,210.68 126.00,211.25"/>
    </edge>
    <edge id=":n12_23" function="internal">
        <lane id=":n12_23_0" index="0" disallow="pedestrian" speed="11.11" length="24.27" width="3.50" shape="110.89,207.68 110.64,209.80 107.31,216.44 101.77,220.42 94.00,221.75"/>
    </edge>
    <edge id=":n12_13" function="internal">
        <lane id=":n12_13_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="94.00,211.25 98.70,210.58 102.06,208.56 104.08,205.20 104.18,204.50"/>
    </edge>
    <edge id=":n12_14" function="internal">
        <lane id=":n12_14_0" index="0" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="94.00,211.25 126.00,211.25"/>
        <lane id=":n12_14_1" index="1" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="94.00,214.75 126.00,214.75"/>
        <lane id=":n12_14_2" index="2" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="94.00,218.25 126.00,218.25"/>
    </edge>
    <edge id=":n12_17" function="internal">
        <lane id=":n12_17_0" index="0" disallow="pedestrian" speed="11.11" length="5.12" width="3.50" shape="94.00,218.25 99.05,219.11"/>
    </edge>
    <edge id=":n12_24" function="internal">
        <lane id=":n12_24_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="104.18,204.50 104.75,200.50"/>
    </edge>
    <edge id=":n12_25" function="internal">
        <lane id=":n12_25_0" index="0" disallow="pedestrian" speed="11.11" length="26.38" width="3.50" shape="99.05,219.11 101.77,219.58 107.31,223.56 110.64,230.20 111.75,239.50"/>
    </edge>
    <edge id=":n12_c0" function="crossing" crossingEdges="n12_n13 n13_n12">
        <lane id=":n12_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="117.00,237.50 103.00,237.50" outlineShape="117.10,239.50 102.90,239.50 102.75,236.75 102.33,235.50 117.67,235.50 117.25,236.75"/>
    </edge>
    <edge id=":n12_c1" function="crossing" crossingEdges="n12_bn bn_n12">
        <lane id=":n12_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="124.00,209.50 124.00,230.50" outlineShape="126.00,209.40 126.00,230.60 123.25,230.75 122.00,231.17 122.00,208.83 123.25,209.25"/>
    </edge>
    <edge id=":n12_c2" function="crossing" crossingEdges="n12_n11 n11_n12">
        <lane id=":n12_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="103.00,202.50 117.00,202.50" outlineShape="102.90,200.50 117.10,200.50 117.25,203.25 117.67,204.50 102.33,204.50 102.75,203.25"/>
    </edge>
    <edge id=":n12_c3" function="crossing" crossingEdges="n12_n02 n02_n12">
        <lane id=":n12_c3_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="96.00,230.50 96.00,209.50" outlineShape="94.00,230.60 94.00,209.40 96.75,209.25 98.00,208.83 98.00,231.17 96.75,230.75"/>
    </edge>
    <edge id=":n12_w0" function="walkingarea">
        <lane id=":n12_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="94.00,230.50 94.00,232.50 101.00,239.50 103.00,239.50 102.75,236.75 102.00,234.50 100.75,232.75 99.00,231.50 96.75,230.75"/>
    </edge>
    <edge id=":n12_w1" function="walkingarea">
        <lane id=":n12_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="117.00,239.50 119.00,239.50 126.00,232.50 126.00,230.50 123.25,230.75 121.00,231.50 119.25,232.75 118.00,234.50 117.25,236.75"/>
    </edge>
    <edge id=":n12_w2" function="walkingarea">
        <lane id=":n12_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="126.00,209.50 126.00,207.50 119.00,200.50 117.00,200.50 117.25,203.25 118.00,205.50 119.25,207.25 121.00,208.50 123.25,209.25"/>
    </edge>
    <edge id=":n12_w3" function="walkingarea">
        <lane id=":n12_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="103.00,200.50 101.00,200.50 94.00,207.50 94.00,209.50 96.75,209.25 99.00,208.50 100.75,207.25 102.00,205.50 102.75,203.25"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="126.00,335.25 94.00,335.25"/>
        <lane id=":n13_0_1" index="1" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="126.00,331.75 94.00,331.75"/>
    </edge>
    <edge id=":n13_2" function="internal">
        <lane id=":n13_2_0" index="0" disallow="pedestrian" speed="11.11" length="6.07" width="3.50" shape="126.00,331.75 119.99,330.89"/>
    </edge>
    <edge id=":n13_8" function="internal">
        <lane id=":n13_8_0" index="0" disallow="pedestrian" speed="11.11" length="22.55" width="3.50" shape="119.99,330.89 118.23,330.64 112.69,327.31 109.36,321.77 108.25,314.00"/>
    </edge>
    <edge id=":n13_3" function="internal">
        <lane id=":n13_3_0" index="0" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="115.25,314.00 115.92,318.70 117.94,322.06 121.30,324.08 126.00,324.75"/>
    </edge>
    <edge id=":n13_4" function="internal">
        <lane id=":n13_4_0" index="0" disallow="pedestrian" speed="11.11" length="28.63" width="3.50" shape="111.75,314.00 110.64,321.77 107.31,327.31 101.77,330.64 94.00,331.75"/>
    </edge>
    <edge id=":n13_5" function="internal">
        <lane id=":n13_5_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="94.00,324.75 98.70,324.08 102.06,322.06 104.08,318.70 104.18,318.00"/>
    </edge>
    <edge id=":n13_6" function="internal">
        <lane id=":n13_6_0" index="0" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="94.00,324.75 126.00,324.75"/>
        <lane id=":n13_6_1" index="1" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="94.00,328.25 126.00,328.25"/>
    </edge>
    <edge id=":n13_9" function="internal">
        <lane id=":n13_9_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="104.18,318.00 104.75,314.00"/>
    </edge>
    <edge id=":n13_c0" function="crossing" crossingEdges="n13_n23 n23_n13">
        <lane id=":n13_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="124.00,323.00 124.00,337.00" outlineShape="126.00,323.00 126.00,337.00 122.00,337.00 122.00,322.33 123.25,322.75"/>
    </edge>
    <edge id=":n13_c1" function="crossing" crossingEdges="n13_n12 n12_n13">
        <lane id=":n13_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="103.00,316.00 117.00,316.00" outlineShape="102.90,314.00 117.10,314.00 117.25,316.75 117.67,318.00 102.33,318.00 102.75,316.75"/>
    </edge>
    <edge id=":n13_c2" function="crossing" crossingEdges="n13_n03 n03_n13">
        <lane id=":n13_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="96.00,337.00 96.00,323.00" outlineShape="94.00,337.00 94.00,323.00 96.75,322.75 98.00,322.33 98.00,337.00"/>
    </edge>
    <edge id=":n13_w0" function="walkingarea">
        <lane id=":n13_w0_0" index="0" allow="pedestrian" speed="2.78" length="20.75" width="4.00" shape="98.00,337.00 94.00,337.00 94.00,339.00 126.00,339.00 126.00,337.00 122.00,337.00"/>
    </edge>
    <edge id=":n13_w1" function="walkingarea">
        <lane id=":n13_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="126.00,323.00 126.00,321.00 119.00,314.00 117.00,314.00 117.25,316.75 118.00,319.00 119.25,320.75 121.00,322.00 123.25,322.75"/>
    </edge>
    <edge id=":n13_w2" function="walkingarea">
        <lane id=":n13_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="103.00,314.00 101.00,314.00 94.00,321.00 94.00,323.00 96.75,322.75 99.00,322.00 100.75,320.75 102.00,319.00 102.75,316.75"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="214.75,16.00 214.08,11.30 212.06,7.94 208.70,5.92 204.00,5.25"/>
    </edge>
    <edge id=":n20_1" function="internal">
        <lane id=":n20_1_0" index="0" disallow="pedestrian" speed="11.11" length="28.63" width="3.50" shape="218.25,16.00 219.36,8.23 222.69,2.69 228.23,-0.64 236.00,-1.75"/>
    </edge>
    <edge id=":n20_2" function="internal">
        <lane id=":n20_2_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="236.00,5.25 231.30,5.92 227.94,7.94 225.92,11.30 225.82,12.00"/>
    </edge>
    <edge id=":n20_3" function="internal">
        <lane id=":n20_3_0" index="0" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="236.00,5.25 204.00,5.25"/>
        <lane id=":n20_3_1" index="1" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="236.00,1.75 204.00,1.75"/>
    </edge>
    <edge id=":n20_8" function="internal">
        <lane id=":n20_8_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="225.82,12.00 225.25,16.00"/>
    </edge>
    <edge id=":n20_5" function="internal">
        <lane id=":n20_5_0" index="0" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="204.00,-5.25 236.00,-5.25"/>
        <lane id=":n20_5_1" index="1" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="204.00,-1.75 236.00,-1.75"/>
    </edge>
    <edge id=":n20_7" function="internal">
        <lane id=":n20_7_0" index="0" disallow="pedestrian" speed="11.11" length="6.07" width="3.50" shape="204.00,-1.75 210.01,-0.89"/>
    </edge>
    <edge id=":n20_9" function="internal">
        <lane id=":n20_9_0" index="0" disallow="pedestrian" speed="11.11" length="22.55" width="3.50" shape="210.01,-0.89 211.77,-0.64 217.31,2.69 220.64,8.23 221.75,16.00"/>
    </edge>
    <edge id=":n20_c0" function="crossing" crossingEdges="n20_n21 n21_n20">
        <lane id=":n20_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="227.00,14.00 213.00,14.00" outlineShape="227.10,16.00 212.90,16.00 212.75,13.25 212.33,12.00 227.67,12.00 227.25,13.25"/>
    </edge>
    <edge id=":n20_c1" function="crossing" crossingEdges="n20_n30 n30_n20">
        <lane id=":n20_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="234.00,-7.00 234.00,7.00" outlineShape="236.00,-7.10 236.00,7.10 233.25,7.25 232.00,7.67 232.00,-7.00"/>
    </edge>
    <edge id=":n20_c2" function="crossing" crossingEdges="n20_bs bs_n20">
        <lane id=":n20_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="206.00,7.00 206.00,-7.00" outlineShape="204.00,7.10 204.00,-7.10 208.00,-7.00 208.00,7.67 206.75,7.25"/>
    </edge>
    <edge id=":n20_w0" function="walkingarea">
        <lane id=":n20_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="204.00,7.00 204.00,9.00 211.00,16.00 213.00,16.00 212.75,13.25 212.00,11.00 210.75,9.25 209.00,8.00 206.75,7.25"/>
    </edge>
    <edge id=":n20_w1" function="walkingarea">
        <lane id=":n20_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="227.00,16.00 229.00,16.00 236.00,9.00 236.00,7.00 233.25,7.25 231.00,8.00 229.25,9.25 228.00,11.00 227.25,13.25"/>
    </edge>
    <edge id=":n20_w2" function="walkingarea">
        <lane id=":n20_w2_0" index="0" allow="pedestrian" speed="2.78" length="20.75" width="4.00" shape="232.00,-7.00 236.00,-7.00 236.00,-9.00 204.00,-9.00 204.00,-7.00 208.00,-7.00"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="214.75,129.50 214.08,124.80 212.06,121.44 208.70,119.42 208.00,119.32"/>
    </edge>
    <edge id=":n21_1" function="internal">
        <lane id=":n21_1_0" index="0" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="214.75,129.50 214.75,90.50"/>
        <lane id=":n21_1_1" index="1" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="218.25,129.50 218.25,90.50"/>
    </edge>
    <edge id=":n21_3" function="internal">
        <lane id=":n21_3_0" index="0" disallow="pedestrian" speed="11.11" length="7.23" width="3.50" shape="218.25,129.50 219.11,122.32"/>
    </edge>
    <edge id=":n21_18" function="internal">
        <lane id=":n21_18_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="208.00,119.32 204.00,118.75"/>
    </edge>
    <edge id=":n21_19" function="internal">
        <lane id=":n21_19_0" index="0" disallow="pedestrian" speed="11.11" length="24.27" width="3.50" shape="219.11,122.32 219.36,120.20 222.69,113.56 228.23,109.58 236.00,108.25"/>
    </edge>
    <edge id=":n21_4" function="internal">
        <lane id=":n21_4_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="236.00,118.75 231.30,119.42 227.94,121.44 225.92,124.80 225.82,125.50"/>
    </edge>
    <edge id=":n21_5" function="internal">
        <lane id=":n21_5_0" index="0" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="236.00,118.75 204.00,118.75"/>
        <lane id=":n21_5_1" index="1" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="236.00,115.25 204.00,115.25"/>
        <lane id=":n21_5_2" index="2" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="236.00,111.75 204.00,111.75"/>
    </edge>
    <edge id=":n21_8" function="internal">
        <lane id=":n21_8_0" index="0" disallow="pedestrian" speed="11.11" length="5.12" width="3.50" shape="236.00,111.75 230.95,110.89"/>
    </edge>
    <edge id=":n21_20" function="internal">
        <lane id=":n21_20_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="225.82,125.50 225.25,129.50"/>
    </edge>
    <edge id=":n21_21" function="internal">
        <lane id=":n21_21_0" index="0" disallow="pedestrian" speed="11.11" length="26.38" width="3.50" shape="230.95,110.89 228.23,110.42 222.69,106.44 219.36,99.80 218.25,90.50"/>
    </edge>
    <edge id=":n21_9" function="internal">
        <lane id=":n21_9_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="225.25,90.50 225.92,95.20 227.94,98.56 231.30,100.58 232.00,100.68"/>
    </edge>
    <edge id=":n21_10" function="internal">
        <lane id=":n21_10_0" index="0" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="225.25,90.50 225.25,129.50"/>
        <lane id=":n21_10_1" index="1" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="221.75,90.50 221.75,129.50"/>
    </edge>
    <edge id=":n21_12" function="internal">
        <lane id=":n21_12_0" index="0" disallow="pedestrian" speed="11.11" length="7.23" width="3.50" shape="221.75,90.50 220.89,97.68"/>
    </edge>
    <edge id=":n21_22" function="internal">
        <lane id=":n21_22_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="232.00,100.68 236.00,101.25"/>
    </edge>
    <edge id=":n21_23" function="internal">
        <lane id=":n21_23_0" index="0" disallow="pedestrian" speed="11.11" length="24.27" width="3.50" shape="220.89,97.68 220.64,99.80 217.31,106.44 211.77,110.42 204.00,111.75"/>
    </edge>
    <edge id=":n21_13" function="internal">
        <lane id=":n21_13_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="204.00,101.25 208.70,100.58 212.06,98.56 214.08,95.20 214.18,94.50"/>
    </edge>
    <edge id=":n21_14" function="internal">
        <lane id=":n21_14_0" index="0" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="204.00,101.25 236.00,101.25"/>
        <lane id=":n21_14_1" index="1" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="204.00,104.75 236.00,104.75"/>
        <lane id=":n21_14_2" index="2" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="204.00,108.25 236.00,108.25"/>
    </edge>
    <edge id=":n21_17" function="internal">
        <lane id=":n21_17_0" index="0" disallow="pedestrian" speed="11.11" length="5.12" width="3.50" shape="204.00,108.25 209.05,109.11"/>
    </edge>
    <edge id=":n21_24" function="internal">
        <lane id=":n21_24_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="214.18,94.50 214.75,90.50"/>
    </edge>
    <edge id=":n21_25" function="internal">
        <lane id=":n21_25_0" index="0" disallow="pedestrian" speed="11.11" length="26.38" width="3.50" shape="209.05,109.11 211.77,109.58 217.31,113.56 220.64,120.20 221.75,129.50"/>
    </edge>
    <edge id=":n21_c0" function="crossing" crossingEdges="n21_n22 n22_n21">
        <lane id=":n21_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="227.00,127.50 213.00,127.50" outlineShape="227.10,129.50 212.90,129.50 212.75,126.75 212.33,125.50 227.67,125.50 227.25,126.75"/>
    </edge>
    <edge id=":n21_c1" function="crossing" crossingEdges="n21_n31 n31_n21">
        <lane id=":n21_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="234.00,99.50 234.00,120.50" outlineShape="236.00,99.40 236.00,120.60 233.25,120.75 232.00,121.17 232.00,98.83 233.25,99.25"/>
    </edge>
    <edge id=":n21_c2" function="crossing" crossingEdges="n21_n20 n20_n21">
        <lane id=":n21_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="213.00,92.50 227.00,92.50" outlineShape="212.90,90.50 227.10,90.50 227.25,93.25 227.67,94.50 212.33,94.50 212.75,93.25"/>
    </edge>
    <edge id=":n21_c3" function="crossing" crossingEdges="n21_n11 n11_n21">
        <lane id=":n21_c3_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="206.00,120.50 206.00,99.50" outlineShape="204.00,120.60 204.00,99.40 206.75,99.25 208.00,98.83 208.00,121.17 206.75,120.75"/>
    </edge>
    <edge id=":n21_w0" function="walkingarea">
        <lane id=":n21_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="204.00,120.50 204.00,122.50 211.00,129.50 213.00,129.50 212.75,126.75 212.00,124.50 210.75,122.75 209.00,121.50 206.75,120.75"/>
    </edge>
    <edge id=":n21_w1" function="walkingarea">
        <lane id=":n21_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="227.00,129.50 229.00,129.50 236.00,122.50 236.00,120.50 233.25,120.75 231.00,121.50 229.25,122.75 228.00,124.50 227.25,126.75"/>
    </edge>
    <edge id=":n21_w2" function="walkingarea">
        <lane id=":n21_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="236.00,99.50 236.00,97.50 229.00,90.50 227.00,90.50 227.25,93.25 228.00,95.50 229.25,97.25 231.00,98.50 233.25,99.25"/>
    </edge>
    <edge id=":n21_w3" function="walkingarea">
        <lane id=":n21_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="213.00,90.50 211.00,90.50 204.00,97.50 204.00,99.50 206.75,99.25 209.00,98.50 210.75,97.25 212.00,95.50 212.75,93.25"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="214.75,239.50 214.08,234.80 212.06,231.44 208.70,229.42 208.00,229.32"/>
    </edge>
    <edge id=":n22_1" function="internal">
        <lane id=":n22_1_0" index="0" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="214.75,239.50 214.75,200.50"/>
        <lane id=":n22_1_1" index="1" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="218.25,239.50 218.25,200.50"/>
    </edge>
    <edge id=":n22_3" function="internal">
        <lane id=":n22_3_0" index="0" disallow="pedestrian" speed="11.11" length="7.23" width="3.50" shape="218.25,239.50 219.11,232.32"/>
    </edge>
    <edge id=":n22_18" function="internal">
        <lane id=":n22_18_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="208.00,229.32 204.00,228.75"/>
    </edge>
    <edge id=":n22_19" function="internal">
        <lane id=":n22_19_0" index="0" disallow="pedestrian" speed="11.11" length="24.27" width="3.50" shape="219.11,232.32 219.36,230.20 222.69,223.56 228.23,219.58 236.00,218.25"/>
    </edge>
    <edge id=":n22_4" function="internal">
        <lane id=":n22_4_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="236.00,228.75 231.30,229.42 227.94,231.44 225.92,234.80 225.82,235.50"/>
    </edge>
    <edge id=":n22_5" function="internal">
        <lane id=":n22_5_0" index="0" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="236.00,228.75 204.00,228.75"/>
        <lane id=":n22_5_1" index="1" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="236.00,225.25 204.00,225.25"/>
        <lane id=":n22_5_2" index="2" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="236.00,221.75 204.00,221.75"/>
    </edge>
    <edge id=":n22_8" function="internal">
        <lane id=":n22_8_0" index="0" disallow="pedestrian" speed="11.11" length="5.12" width="3.50" shape="236.00,221.75 230.95,220.89"/>
    </edge>
    <edge id=":n22_20" function="internal">
        <lane id=":n22_20_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="225.82,235.50 225.25,239.50"/>
    </edge>
    <edge id=":n22_21" function="internal">
        <lane id=":n22_21_0" index="0" disallow="pedestrian" speed="11.11" length="26.38" width="3.50" shape="230.95,220.89 228.23,220.42 222.69,216.44 219.36,209.80 218.25,200.50"/>
    </edge>
    <edge id=":n22_9" function="internal">
        <lane id=":n22_9_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="225.25,200.50 225.92,205.20 227.94,208.56 231.30,210.58 232.00,210.68"/>
    </edge>
    <edge id=":n22_10" function="internal">
        <lane id=":n22_10_0" index="0" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="225.25,200.50 225.25,239.50"/>
        <lane id=":n22_10_1" index="1" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="221.75,200.50 221.75,239.50"/>
    </edge>
    <edge id=":n22_12" function="internal">
        <lane id=":n22_12_0" index="0" disallow="pedestrian" speed="11.11" length="7.23" width="3.50" shape="221.75,200.50 220.89,207.68"/>
    </edge>
    <edge id=":n22_22" function="internal">
        <lane id=":n22_22_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="232.00,210.68 236.00,211.25"/>
    </edge>
    <edge id=":n22_23" function="internal">
        <lane id=":n22_23_0" index="0" disallow="pedestrian" speed="11.11" length="24.27" width="3.50" shape="220.89,207.68 220.64,209.80 217.31,216.44 211.77,220.42 204.00,221.75"/>
    </edge>
    <edge id=":n22_13" function="internal">
        <lane id=":n22_13_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="204.00,211.25 208.70,210.58 212.06,208.56 214.08,205.20 214.18,204.50"/>
    </edge>
    <edge id=":n22_14" function="internal">
        <lane id=":n22_14_0" index="0" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="204.00,211.25 236.00,211.25"/>
        <lane id=":n22_14_1" index="1" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="204.00,214.75 236.00,214.75"/>
        <lane id=":n22_14_2" index="2" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="204.00,218.25 236.00,218.25"/>
    </edge>
    <edge id=":n22_17" function="internal">
        <lane id=":n22_17_0" index="0" disallow="pedestrian" speed="11.11" length="5.12" width="3.50" shape="204.00,218.25 209.05,219.11"/>
    </edge>
    <edge id=":n22_24" function="internal">
        <lane id=":n22_24_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="214.18,204.50 214.75,200.50"/>
    </edge>
    <edge id=":n22_25" function="internal">
        <lane id=":n22_25_0" index="0" disallow="pedestrian" speed="11.11" length="26.38" width="3.50" shape="209.05,219.11 211.77,219.58 217.31,223.56 220.64,230.20 221.75,239.50"/>
    </edge>
    <edge id=":n22_c0" function="crossing" crossingEdges="n22_n23 n23_n22">
        <lane id=":n22_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="227.00,237.50 213.00,237.50" outlineShape="227.10,239.50 212.90,239.50 212.75,236.75 212.33,235.50 227.67,235.50 227.25,236.75"/>
    </edge>
    <edge id=":n22_c1" function="crossing" crossingEdges="n22_n32 n32_n22">
        <lane id=":n22_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="234.00,209.50 234.00,230.50" outlineShape="236.00,209.40 236.00,230.60 233.25,230.75 232.00,231.17 232.00,208.83 233.25,209.25"/>
    </edge>
    <edge id=":n22_c2" function="crossing" crossingEdges="n22_n21 n21_n22">
        <lane id=":n22_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="213.00,202.50 227.00,202.50" outlineShape="212.90,200.50 227.10,200.50 227.25,203.25 227.67,204.50 212.33,204.50 212.75,203.25"/>
    </edge>
    <edge id=":n22_c3" function="crossing" crossingEdges="n22_bn bn_n22">
        <lane id=":n22_c3_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="206.00,230.50 206.00,209.50" outlineShape="204.00,230.60 204.00,209.40 206.75,209.25 208.00,208.83 208.00,231.17 206.75,230.75"/>
    </edge>
    <edge id=":n22_w0" function="walkingarea">
        <lane id=":n22_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="204.00,230.50 204.00,232.50 211.00,239.50 213.00,239.50 212.75,236.75 212.00,234.50 210.75,232.75 209.00,231.50 206.75,230.75"/>
    </edge>
    <edge id=":n22_w1" function="walkingarea">
        <lane id=":n22_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="227.00,239.50 229.00,239.50 236.00,232.50 236.00,230.50 233.25,230.75 231.00,231.50 229.25,232.75 228.00,234.50 227.25,236.75"/>
    </edge>
    <edge id=":n22_w2" function="walkingarea">
        <lane id=":n22_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="236.00,209.50 236.00,207.50 229.00,200.50 227.00,200.50 227.25,203.25 228.00,205.50 229.25,207.25 231.00,208.50 233.25,209.25"/>
    </edge>
    <edge id=":n22_w3" function="walkingarea">
        <lane id=":n22_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="213.00,200.50 211.00,200.50 204.00,207.50 204.00,209.50 206.75,209.25 209.00,208.50 210.75,207.25 212.00,205.50 212.75,203.25"/>
    </edge>
    <edge id=":n23_0" function="internal">
        <lane id=":n23_0_0" index="0" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="236.00,335.25 204.00,335.25"/>
        <lane id=":n23_0_1" index="1" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="236.00,331.75 204.00,331.75"/>
    </edge>
    <edge id=":n23_2" function="internal">
        <lane id=":n23_2_0" index="0" disallow="pedestrian" speed="11.11" length="6.07" width="3.50" shape="236.00,331.75 229.99,330.89"/>
    </edge>
    <edge id=":n23_8" function="internal">
        <lane id=":n23_8_0" index="0" disallow="pedestrian" speed="11.11" length="22.55" width="3.50" shape="229.99,330.89 228.23,330.64 222.69,327.31 219.36,321.77 218.25,314.00"/>
    </edge>
    <edge id=":n23_3" function="internal">
        <lane id=":n23_3_0" index="0" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="225.25,314.00 225.92,318.70 227.94,322.06 231.30,324.08 236.00,324.75"/>
    </edge>
    <edge id=":n23_4" function="internal">
        <lane id=":n23_4_0" index="0" disallow="pedestrian" speed="11.11" length="28.63" width="3.50" shape="221.75,314.00 220.64,321.77 217.31,327.31 211.77,330.64 204.00,331.75"/>
    </edge>
    <edge id=":n23_5" function="internal">
        <lane id=":n23_5_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="204.00,324.75 208.70,324.08 212.06,322.06 214.08,318.70 214.18,318.00"/>
    </edge>
    <edge id=":n23_6" function="internal">
        <lane id=":n23_6_0" index="0" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="204.00,324.75 236.00,324.75"/>
        <lane id=":n23_6_1" index="1" disallow="pedestrian" speed="11.11" length="32.00" width="3.50" shape="204.00,328.25 236.00,328.25"/>
    </edge>
    <edge id=":n23_9" function="internal">
        <lane id=":n23_9_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="214.18,318.00 214.75,314.00"/>
    </edge>
    <edge id=":n23_c0" function="crossing" crossingEdges="n23_n33 n33_n23">
        <lane id=":n23_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="234.00,323.00 234.00,337.00" outlineShape="236.00,323.00 236.00,337.00 232.00,337.00 232.00,322.33 233.25,322.75"/>
    </edge>
    <edge id=":n23_c1" function="crossing" crossingEdges="n23_n22 n22_n23">
        <lane id=":n23_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="213.00,316.00 227.00,316.00" outlineShape="212.90,314.00 227.10,314.00 227.25,316.75 227.67,318.00 212.33,318.00 212.75,316.75"/>
    </edge>
    <edge id=":n23_c2" function="crossing" crossingEdges="n23_n13 n13_n23">
        <lane id=":n23_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="206.00,337.00 206.00,323.00" outlineShape="204.00,337.00 204.00,323.00 206.75,322.75 208.00,322.33 208.00,337.00"/>
    </edge>
    <edge id=":n23_w0" function="walkingarea">
        <lane id=":n23_w0_0" index="0" allow="pedestrian" speed="2.78" length="20.75" width="4.00" shape="208.00,337.00 204.00,337.00 204.00,339.00 236.00,339.00 236.00,337.00 232.00,337.00"/>
    </edge>
    <edge id=":n23_w1" function="walkingarea">
        <lane id=":n23_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="236.00,323.00 236.00,321.00 229.00,314.00 227.00,314.00 227.25,316.75 228.00,319.00 229.25,320.75 231.00,322.00 233.25,322.75"/>
    </edge>
    <edge id=":n23_w2" function="walkingarea">
        <lane id=":n23_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="213.00,314.00 211.00,314.00 204.00,321.00 204.00,323.00 206.75,322.75 209.00,322.00 210.75,320.75 212.00,319.00 212.75,316.75"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="324.75,9.00 324.52,7.36 323.81,6.19 322.64,5.48 321.00,5.25"/>
        <lane id=":n30_0_1" index="1" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="328.25,9.00 327.80,5.83 326.44,3.56 324.17,2.20 321.00,1.75"/>
    </edge>
    <edge id=":n30_2" function="internal">
        <lane id=":n30_2_0" index="0" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="321.00,-5.25 327.23,-4.36 331.69,-1.69 334.36,2.77 335.25,9.00"/>
        <lane id=":n30_2_1" index="1" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="321.00,-1.75 325.70,-1.08 329.06,0.94 331.08,4.30 331.75,9.00"/>
    </edge>
    <edge id=":n30_c0" function="crossing" crossingEdges="n30_n31 n31_n30">
        <lane id=":n30_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="337.00,7.00 323.00,7.00" outlineShape="337.00,9.00 323.00,9.00 321.00,7.00 321.00,9.00 322.95,9.00 323.00,5.00 337.00,5.00 336.64,5.00"/>
    </edge>
    <edge id=":n30_w0" function="walkingarea">
        <lane id=":n30_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="321.00,7.00 321.00,9.00 323.00,9.00 322.94,8.39 322.78,7.89 322.50,7.50 322.11,7.22 321.61,7.06"/>
    </edge>
    <edge id=":n30_w1" function="walkingarea">
        <lane id=":n30_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.07" width="4.00" shape="337.00,9.00 339.00,9.00 338.50,3.50 337.00,-1.00 334.50,-4.50 331.00,-7.00 326.50,-8.50 321.00,-9.00 321.00,-7.00 325.89,-6.56 329.89,-5.22 333.00,-3.00 335.22,0.11 336.56,4.11"/>
    </edge>
    <edge id=":n31_0" function="internal">
        <lane id=":n31_0_0" index="0" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="324.75,129.50 324.08,124.80 322.06,121.44 318.70,119.42 314.00,118.75"/>
        <lane id=":n31_0_1" index="1" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="328.25,129.50 327.36,123.27 324.69,118.81 320.23,116.14 314.00,115.25"/>
    </edge>
    <edge id=":n31_2" function="internal">
        <lane id=":n31_2_0" index="0" disallow="pedestrian" speed="11.11" length="39.09" width="3.50" shape="328.25,129.50 327.70,119.19 326.50,110.00 325.30,100.81 324.75,90.50"/>
        <lane id=":n31_2_1" index="1" disallow="pedestrian" speed="11.11" length="39.09" width="3.50" shape="328.25,129.50 328.25,90.50"/>
    </edge>
    <edge id=":n31_4" function="internal">
        <lane id=":n31_4_0" index="0" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="335.25,90.50 335.25,129.50"/>
        <lane id=":n31_4_1" index="1" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="331.75,90.50 331.75,129.50"/>
    </edge>
    <edge id=":n31_6" function="internal">
        <lane id=":n31_6_0" index="0" disallow="pedestrian" speed="11.11" length="34.46" width="3.50" shape="331.75,90.50 330.64,101.33 327.31,109.06 321.77,113.70 314.00,115.25"/>
        <lane id=":n31_6_1" index="1" disallow="pedestrian" speed="11.11" length="31.50" width="3.50" shape="331.75,90.50 330.64,99.80 327.31,106.44 321.77,110.42 314.00,111.75"/>
    </edge>
    <edge id=":n31_8" function="internal">
        <lane id=":n31_8_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="314.00,101.25 318.70,100.58 322.06,98.56 324.08,95.20 324.18,94.50"/>
        <lane id=":n31_8_1" index="1" disallow="pedestrian" speed="10.07" length="18.94" width="3.50" shape="314.00,104.75 320.23,103.86 324.69,101.19 327.36,96.73 327.68,94.50"/>
    </edge>
    <edge id=":n31_10" function="internal">
        <lane id=":n31_10_0" index="0" disallow="pedestrian" speed="11.11" length="31.50" width="3.50" shape="314.00,108.25 321.77,109.58 327.31,113.56 330.64,120.20 331.75,129.50"/>
    </edge>
    <edge id=":n31_11" function="internal">
        <lane id=":n31_11_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="324.18,94.50 324.75,90.50"/>
        <lane id=":n31_11_1" index="1" disallow="pedestrian" speed="10.07" length="4.04" width="3.50" shape="327.68,94.50 328.25,90.50"/>
    </edge>
    <edge id=":n31_c0" function="crossing" crossingEdges="n31_n32 n32_n31">
        <lane id=":n31_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="337.00,127.50 323.00,127.50" outlineShape="337.00,129.50 323.00,129.50 322.75,126.75 322.33,125.50 337.00,125.50"/>
    </edge>
    <edge id=":n31_c1" function="crossing" crossingEdges="n31_n30 n30_n31">
        <lane id=":n31_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="323.00,92.50 337.00,92.50" outlineShape="323.00,90.50 337.00,90.50 337.00,94.50 322.33,94.50 322.75,93.25"/>
    </edge>
    <edge id=":n31_c2" function="crossing" crossingEdges="n31_n21 n21_n31">
        <lane id=":n31_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="316.00,120.50 316.00,99.50" outlineShape="314.00,120.60 314.00,99.40 316.75,99.25 318.00,98.83 318.00,121.17 316.75,120.75"/>
    </edge>
    <edge id=":n31_w0" function="walkingarea">
        <lane id=":n31_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="314.00,120.50 314.00,122.50 321.00,129.50 323.00,129.50 322.75,126.75 322.00,124.50 320.75,122.75 319.00,121.50 316.75,120.75"/>
    </edge>
    <edge id=":n31_w1" function="walkingarea">
        <lane id=":n31_w1_0" index="0" allow="pedestrian" speed="2.78" length="25.42" width="4.00" shape="337.00,125.50 337.00,129.50 339.00,129.50 339.00,90.50 337.00,90.50 337.00,94.50"/>
    </edge>
    <edge id=":n31_w2" function="walkingarea">
        <lane id=":n31_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="323.00,90.50 321.00,90.50 314.00,97.50 314.00,99.50 316.75,99.25 319.00,98.50 320.75,97.25 322.00,95.50 322.75,93.25"/>
    </edge>
    <edge id=":n32_0" function="internal">
        <lane id=":n32_0_0" index="0" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="324.75,239.50 324.08,234.80 322.06,231.44 318.70,229.42 314.00,228.75"/>
        <lane id=":n32_0_1" index="1" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="328.25,239.50 327.36,233.27 324.69,228.81 320.23,226.14 314.00,225.25"/>
    </edge>
    <edge id=":n32_2" function="internal">
        <lane id=":n32_2_0" index="0" disallow="pedestrian" speed="11.11" length="39.09" width="3.50" shape="328.25,239.50 327.70,229.19 326.50,220.00 325.30,210.81 324.75,200.50"/>
        <lane id=":n32_2_1" index="1" disallow="pedestrian" speed="11.11" length="39.09" width="3.50" shape="328.25,239.50 328.25,200.50"/>
    </edge>
    <edge id=":n32_4" function="internal">
        <lane id=":n32_4_0" index="0" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="335.25,200.50 335.25,239.50"/>
        <lane id=":n32_4_1" index="1" disallow="pedestrian" speed="11.11" length="39.00" width="3.50" shape="331.75,200.50 331.75,239.50"/>
    </edge>
    <edge id=":n32_6" function="internal">
        <lane id=":n32_6_0" index="0" disallow="pedestrian" speed="11.11" length="34.46" width="3.50" shape="331.75,200.50 330.64,211.33 327.31,219.06 321.77,223.70 314.00,225.25"/>
        <lane id=":n32_6_1" index="1" disallow="pedestrian" speed="11.11" length="31.50" width="3.50" shape="331.75,200.50 330.64,209.80 327.31,216.44 321.77,220.42 314.00,221.75"/>
    </edge>
    <edge id=":n32_8" function="internal">
        <lane id=":n32_8_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="314.00,211.25 318.70,210.58 322.06,208.56 324.08,205.20 324.18,204.50"/>
        <lane id=":n32_8_1" index="1" disallow="pedestrian" speed="10.07" length="18.94" width="3.50" shape="314.00,214.75 320.23,213.86 324.69,211.19 327.36,206.73 327.68,204.50"/>
    </edge>
    <edge id=":n32_10" function="internal">
        <lane id=":n32_10_0" index="0" disallow="pedestrian" speed="11.11" length="31.50" width="3.50" shape="314.00,218.25 321.77,219.58 327.31,223.56 330.64,230.20 331.75,239.50"/>
    </edge>
    <edge id=":n32_11" function="internal">
        <lane id=":n32_11_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="324.18,204.50 324.75,200.50"/>
        <lane id=":n32_11_1" index="1" disallow="pedestrian" speed="10.07" length="4.04" width="3.50" shape="327.68,204.50 328.25,200.50"/>
    </edge>
    <edge id=":n32_c0" function="crossing" crossingEdges="n32_n33 n33_n32">
        <lane id=":n32_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="337.00,237.50 323.00,237.50" outlineShape="337.00,239.50 323.00,239.50 322.75,236.75 322.33,235.50 337.00,235.50"/>
    </edge>
    <edge id=":n32_c1" function="crossing" crossingEdges="n32_n31 n31_n32">
        <lane id=":n32_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="323.00,202.50 337.00,202.50" outlineShape="323.00,200.50 337.00,200.50 337.00,204.50 322.33,204.50 322.75,203.25"/>
    </edge>
    <edge id=":n32_c2" function="crossing" crossingEdges="n32_n22 n22_n32">
        <lane id=":n32_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="316.00,230.50 316.00,209.50" outlineShape="314.00,230.60 314.00,209.40 316.75,209.25 318.00,208.83 318.00,231.17 316.75,230.75"/>
    </edge>
    <edge id=":n32_w0" function="walkingarea">
        <lane id=":n32_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="314.00,230.50 314.00,232.50 321.00,239.50 323.00,239.50 322.75,236.75 322.00,234.50 320.75,232.75 319.00,231.50 316.75,230.75"/>
    </edge>
    <edge id=":n32_w1" function="walkingarea">
        <lane id=":n32_w1_0" index="0" allow="pedestrian" speed="2.78" length="25.42" width="4.00" shape="337.00,235.50 337.00,239.50 339.00,239.50 339.00,200.50 337.00,200.50 337.00,204.50"/>
    </edge>
    <edge id=":n32_w2" function="walkingarea">
        <lane id=":n32_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="323.00,200.50 321.00,200.50 314.00,207.50 314.00,209.50 316.75,209.25 319.00,208.50 320.75,207.25 322.00,205.50 322.75,203.25"/>
    </edge>
    <edge id=":n33_0" function="internal">
        <lane id=":n33_0_0" index="0" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="335.25,321.00 334.36,327.23 331.69,331.69 327.23,334.36 321.00,335.25"/>
        <lane id=":n33_0_1" index="1" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="331.75,321.00 331.08,325.70 329.06,329.06 325.70,331.08 321.00,331.75"/>
    </edge>
    <edge id=":n33_2" function="internal">
        <lane id=":n33_2_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="321.00,324.75 322.64,324.52 323.81,323.81 324.52,322.64 324.75,321.00"/>
        <lane id=":n33_2_1" index="1" disallow="pedestrian" speed="7.34" length="7.52" width="3.50" shape="321.00,328.25 324.17,327.80 326.44,326.44 327.30,325.00"/>
    </edge>
    <edge id=":n33_4" function="internal">
        <lane id=":n33_4_0" index="0" disallow="pedestrian" speed="7.34" length="4.17" width="3.50" shape="327.30,325.00 327.80,324.17 328.25,321.00"/>
    </edge>
    <edge id=":n33_c0" function="crossing" crossingEdges="n33_n32 n32_n33">
        <lane id=":n33_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="323.00,323.00 337.00,323.00" outlineShape="323.00,321.00 337.00,321.00 338.64,325.00 339.00,321.00 337.00,321.00 337.00,325.00 323.00,325.00 321.00,323.00 321.61,322.94 322.11,322.78 322.50,322.50 322.78,322.11 322.94,321.61"/>
    </edge>
    <edge id=":n33_w0" function="walkingarea">
        <lane id=":n33_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.07" width="4.00" shape="321.00,337.00 321.00,339.00 326.50,338.50 331.00,337.00 334.50,334.50 337.00,331.00 338.50,326.50 339.00,321.00 337.00,321.00 336.56,325.89 335.22,329.89 333.00,333.00 329.89,335.22 325.89,336.56"/>
    </edge>
    <edge id=":n33_w1" function="walkingarea">
        <lane id=":n33_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="323.00,321.00 321.00,321.00 321.00,323.00 321.61,322.94 322.11,322.78 322.50,322.50 322.78,322.11 322.94,321.61"/>
    </edge>

    <edge id="bn_bs" from="bn" to="bs" priority="1" shape="165.00,220.00 165.00,180.00,2.80 165.00,160.50,5.46 165.00,140.00,7.00 165.00,80.00,7.00 165.00,56.00,5.20 165.00,40.00,3.12 165.00,0.00">
        <lane id="bn_bs_0" index="0" disallow="pedestrian" speed="8.33" length="185.33" width="3.50" shape="163.25,200.50 163.25,180.00,2.80 163.25,160.50,5.46 163.25,140.00,7.00 163.25,80.00,7.00 163.25,56.00,5.20 163.25,40.00,3.12 163.25,16.00"/>
    </edge>
    <edge id="bn_n12" from="bn" to="n12" priority="3">
        <lane id="bn_n12_0" index="0" allow="pedestrian" speed="11.11" length="28.50" width="2.00" shape="154.50,231.50 126.00,231.50"/>
        <lane id="bn_n12_1" index="1" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="154.50,228.75 126.00,228.75"/>
        <lane id="bn_n12_2" index="2" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="154.50,225.25 126.00,225.25"/>
        <lane id="bn_n12_3" index="3" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="154.50,221.75 126.00,221.75"/>
    </edge>
    <edge id="bn_n22" from="bn" to="n22" priority="3">
        <lane id="bn_n22_0" index="0" allow="pedestrian" speed="11.11" length="28.50" width="2.00" shape="175.50,208.50 204.00,208.50"/>
        <lane id="bn_n22_1" index="1" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="175.50,211.25 204.00,211.25"/>
        <lane id="bn_n22_2" index="2" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="175.50,214.75 204.00,214.75"/>
        <lane id="bn_n22_3" index="3" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="175.50,218.25 204.00,218.25"/>
    </edge>
    <edge id="bs_bn" from="bs" to="bn" priority="1" shape="165.00,0.00 165.00,40.00,3.12 165.00,56.00,5.20 165.00,80.00,7.00 165.00,140.00,7.00 165.00,160.50,5.46 165.00,180.00,2.80 165.00,220.00">
        <lane id="bs_bn_0" index="0" disallow="pedestrian" speed="8.33" length="185.33" width="3.50" shape="166.75,16.00 166.75,40.00,3.12 166.75,56.00,5.20 166.75,80.00,7.00 166.75,140.00,7.00 166.75,160.50,5.46 166.75,180.00,2.80 166.75,200.50"/>
    </edge>
    <edge id="bs_n10" from="bs" to="n10" priority="3">
        <lane id="bs_n10_0" index="0" allow="pedestrian" speed="11.11" length="28.50" width="2.00" shape="154.50,8.00 126.00,8.00"/>
        <lane id="bs_n10_1" index="1" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="154.50,5.25 126.00,5.25"/>
        <lane id="bs_n10_2" index="2" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="154.50,1.75 126.00,1.75"/>
    </edge>
    <edge id="bs_n20" from="bs" to="n20" priority="3">
        <lane id="bs_n20_0" index="0" allow="pedestrian" speed="11.11" length="28.50" width="2.00" shape="175.50,-8.00 204.00,-8.00"/>
        <lane id="bs_n20_1" index="1" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="175.50,-5.25 204.00,-5.25"/>
        <lane id="bs_n20_2" index="2" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="175.50,-1.75 204.00,-1.75"/>
    </edge>
    <edge id="n00_n01" from="n00" to="n01" priority="2">
        <lane id="n00_n01_0" index="0" allow="pedestrian" speed="11.11" length="81.50" width="2.00" shape="8.00,9.00 8.00,90.50"/>
        <lane id="n00_n01_1" index="1" disallow="pedestrian" speed="11.11" length="81.50" width="3.50" shape="5.25,9.00 5.25,90.50"/>
        <lane id="n00_n01_2" index="2" disallow="pedestrian" speed="11.11" length="81.50" width="3.50" shape="1.75,9.00 1.75,90.50"/>
    </edge>
    <edge id="n00_n10" from="n00" to="n10" priority="3">
        <lane id="n00_n10_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="9.00,-8.00 94.00,-8.00"/>
        <lane id="n00_n10_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="9.00,-5.25 94.00,-5.25"/>
        <lane id="n00_n10_2" index="2" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="9.00,-1.75 94.00,-1.75"/>
    </edge>
    <edge id="n01_n00" from="n01" to="n00" priority="2">
        <lane id="n01_n00_0" index="0" allow="pedestrian" speed="11.11" length="81.50" width="2.00" shape="-8.00,90.50 -8.00,9.00"/>
        <lane id="n01_n00_1" index="1" disallow="pedestrian" speed="11.11" length="81.50" width="3.50" shape="-5.25,90.50 -5.25,9.00"/>
        <lane id="n01_n00_2" index="2" disallow="pedestrian" speed="11.11" length="81.50" width="3.50" shape="-1.75,90.50 -1.75,9.00"/>
    </edge>
    <edge id="n01_n02" from="n01" to="n02" priority="2">
        <lane id="n01_n02_0" index="0" allow="pedestrian" speed="11.11" length="71.00" width="2.00" shape="8.00,129.50 8.00,200.50"/>
        <lane id="n01_n02_1" index="1" disallow="pedestrian" speed="11.11" length="71.00" width="3.50" shape="5.25,129.50 5.25,200.50"/>
        <lane id="n01_n02_2" index="2" disallow="pedestrian" speed="11.11" length="71.00" width="3.50" shape="1.75,129.50 1.75,200.50"/>
    </edge>
    <edge id="n01_n11" from="n01" to="n11" priority="3">
        <lane id="n01_n11_0" index="0" allow="pedestrian" speed="11.11" length="78.00" width="2.00" shape="16.00,98.50 94.00,98.50"/>
        <lane id="n01_n11_1" index="1" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="16.00,101.25 94.00,101.25"/>
        <lane id="n01_n11_2" index="2" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="16.00,104.75 94.00,104.75"/>
        <lane id="n01_n11_3" index="3" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="16.00,108.25 94.00,108.25"/>
    </edge>
    <edge id="n02_n01" from="n02" to="n01" priority="2">
        <lane id="n02_n01_0" index="0" allow="pedestrian" speed="11.11" length="71.00" width="2.00" shape="-8.00,200.50 -8.00,129.50"/>
        <lane id="n02_n01_1" index="1" disallow="pedestrian" speed="11.11" length="71.00" width="3.50" shape="-5.25,200.50 -5.25,129.50"/>
        <lane id="n02_n01_2" index="2" disallow="pedestrian" speed="11.11" length="71.00" width="3.50" shape="-1.75,200.50 -1.75,129.50"/>
    </edge>
    <edge id="n02_n03" from="n02" to="n03" priority="2">
        <lane id="n02_n03_0" index="0" allow="pedestrian" speed="11.11" length="81.50" width="2.00" shape="8.00,239.50 8.00,321.00"/>
        <lane id="n02_n03_1" index="1" disallow="pedestrian" speed="11.11" length="81.50" width="3.50" shape="5.25,239.50 5.25,321.00"/>
        <lane id="n02_n03_2" index="2" disallow="pedestrian" speed="11.11" length="81.50" width="3.50" shape="1.75,239.50 1.75,321.00"/>
    </edge>
    <edge id="n02_n12" from="n02" to="n12" priority="3">
        <lane id="n02_n12_0" index="0" allow="pedestrian" speed="11.11" length="78.00" width="2.00" shape="16.00,208.50 94.00,208.50"/>
        <lane id="n02_n12_1" index="1" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="16.00,211.25 94.00,211.25"/>
        <lane id="n02_n12_2" index="2" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="16.00,214.75 94.00,214.75"/>
        <lane id="n02_n12_3" index="3" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="16.00,218.25 94.00,218.25"/>
    </edge>
    <edge id="n03_n02" from="n03" to="n02" priority="2">
        <lane id="n03_n02_0" index="0" allow="pedestrian" speed="11.11" length="81.50" width="2.00" shape="-8.00,321.00 -8.00,239.50"/>
        <lane id="n03_n02_1" index="1" disallow="pedestrian" speed="11.11" length="81.50" width="3.50" shape="-5.25,321.00 -5.25,239.50"/>
        <lane id="n03_n02_2" index="2" disallow="pedestrian" speed="11.11" length="81.50" width="3.50" shape="-1.75,321.00 -1.75,239.50"/>
    </edge>
    <edge id="n03_n13" from="n03" to="n13" priority="3">
        <lane id="n03_n13_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="9.00,322.00 94.00,322.00"/>
        <lane id="n03_n13_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="9.00,324.75 94.00,324.75"/>
        <lane id="n03_n13_2" index="2" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="9.00,328.25 94.00,328.25"/>
    </edge>
    <edge id="n10_bs" from="n10" to="bs" priority="3">
        <lane id="n10_bs_0" index="0" allow="pedestrian" speed="11.11" length="28.50" width="2.00" shape="126.00,-8.00 154.50,-8.00"/>
        <lane id="n10_bs_1" index="1" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="126.00,-5.25 154.50,-5.25"/>
        <lane id="n10_bs_2" index="2" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="126.00,-1.75 154.50,-1.75"/>
    </edge>
    <edge id="n10_n00" from="n10" to="n00" priority="3">
        <lane id="n10_n00_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="94.00,8.00 9.00,8.00"/>
        <lane id="n10_n00_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="94.00,5.25 9.00,5.25"/>
        <lane id="n10_n00_2" index="2" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="94.00,1.75 9.00,1.75"/>
    </edge>
    <edge id="n10_n11" from="n10" to="n11" priority="2">
        <lane id="n10_n11_0" index="0" allow="pedestrian" speed="11.11" length="74.50" width="2.00" shape="118.00,16.00 118.00,90.50"/>
        <lane id="n10_n11_1" index="1" disallow="pedestrian" speed="11.11" length="74.50" width="3.50" shape="115.25,16.00 115.25,90.50"/>
        <lane id="n10_n11_2" index="2" disallow="pedestrian" speed="11.11" length="74.50" width="3.50" shape="111.75,16.00 111.75,90.50"/>
    </edge>
    <edge id="n11_n01" from="n11" to="n01" priority="3">
        <lane id="n11_n01_0" index="0" allow="pedestrian" speed="11.11" length="78.00" width="2.00" shape="94.00,121.50 16.00,121.50"/>
        <lane id="n11_n01_1" index="1" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="94.00,118.75 16.00,118.75"/>
        <lane id="n11_n01_2" index="2" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="94.00,115.25 16.00,115.25"/>
        <lane id="n11_n01_3" index="3" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="94.00,111.75 16.00,111.75"/>
    </edge>
    <edge id="n11_n10" from="n11" to="n10" priority="2">
        <lane id="n11_n10_0" index="0" allow="pedestrian" speed="11.11" length="74.50" width="2.00" shape="102.00,90.50 102.00,16.00"/>
        <lane id="n11_n10_1" index="1" disallow="pedestrian" speed="11.11" length="74.50" width="3.50" shape="104.75,90.50 104.75,16.00"/>
        <lane id="n11_n10_2" index="2" disallow="pedestrian" speed="11.11" length="74.50" width="3.50" shape="108.25,90.50 108.25,16.00"/>
    </edge>
    <edge id="n11_n12" from="n11" to="n12" priority="2">
        <lane id="n11_n12_0" index="0" allow="pedestrian" speed="11.11" length="71.00" width="2.00" shape="118.00,129.50 118.00,200.50"/>
        <lane id="n11_n12_1" index="1" disallow="pedestrian" speed="11.11" length="71.00" width="3.50" shape="115.25,129.50 115.25,200.50"/>
        <lane id="n11_n12_2" index="2" disallow="pedestrian" speed="11.11" length="71.00" width="3.50" shape="111.75,129.50 111.75,200.50"/>
    </edge>
    <edge id="n11_n21" from="n11" to="n21" priority="3">
        <lane id="n11_n21_0" index="0" allow="pedestrian" speed="11.11" length="78.00" width="2.00" shape="126.00,98.50 204.00,98.50"/>
        <lane id="n11_n21_1" index="1" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="126.00,101.25 204.00,101.25"/>
        <lane id="n11_n21_2" index="2" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="126.00,104.75 204.00,104.75"/>
        <lane id="n11_n21_3" index="3" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="126.00,108.25 204.00,108.25"/>
    </edge>
    <edge id="n12_bn" from="n12" to="bn" priority="3">
        <lane id="n12_bn_0" index="0" allow="pedestrian" speed="11.11" length="28.50" width="2.00" shape="126.00,208.50 154.50,208.50"/>
        <lane id="n12_bn_1" index="1" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="126.00,211.25 154.50,211.25"/>
        <lane id="n12_bn_2" index="2" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="126.00,214.75 154.50,214.75"/>
        <lane id="n12_bn_3" index="3" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="126.00,218.25 154.50,218.25"/>
    </edge>
    <edge id="n12_n02" from="n12" to="n02" priority="3">
        <lane id="n12_n02_0" index="0" allow="pedestrian" speed="11.11" length="78.00" width="2.00" shape="94.00,231.50 16.00,231.50"/>
        <lane id="n12_n02_1" index="1" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="94.00,228.75 16.00,228.75"/>
        <lane id="n12_n02_2" index="2" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="94.00,225.25 16.00,225.25"/>
        <lane id="n12_n02_3" index="3" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="94.00,221.75 16.00,221.75"/>
    </edge>
    <edge id="n12_n11" from="n12" to="n11" priority="2">
        <lane id="n12_n11_0" index="0" allow="pedestrian" speed="11.11" length="71.00" width="2.00" shape="102.00,200.50 102.00,129.50"/>
        <lane id="n12_n11_1" index="1" disallow="pedestrian" speed="11.11" length="71.00" width="3.50" shape="104.75,200.50 104.75,129.50"/>
        <lane id="n12_n11_2" index="2" disallow="pedestrian" speed="11.11" length="71.00" width="3.50" shape="108.25,200.50 108.25,129.50"/>
    </edge>
    <edge id="n12_n13" from="n12" to="n13" priority="2">
        <lane id="n12_n13_0" index="0" allow="pedestrian" speed="11.11" length="74.50" width="2.00" shape="118.00,239.50 118.00,314.00"/>
        <lane id="n12_n13_1" index="1" disallow="pedestrian" speed="11.11" length="74.50" width="3.50" shape="115.25,239.50 115.25,314.00"/>
        <lane id="n12_n13_2" index="2" disallow="pedestrian" speed="11.11" length="74.50" width="3.50" shape="111.75,239.50 111.75,314.00"/>
    </edge>
    <edge id="n13_n03" from="n13" to="n03" priority="3">
        <lane id="n13_n03_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="94.00,338.00 9.00,338.00"/>
        <lane id="n13_n03_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="94.00,335.25 9.00,335.25"/>
        <lane id="n13_n03_2" index="2" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="94.00,331.75 9.00,331.75"/>
    </edge>
    <edge id="n13_n12" from="n13" to="n12" priority="2">
        <lane id="n13_n12_0" index="0" allow="pedestrian" speed="11.11" length="74.50" width="2.00" shape="102.00,314.00 102.00,239.50"/>
        <lane id="n13_n12_1" index="1" disallow="pedestrian" speed="11.11" length="74.50" width="3.50" shape="104.75,314.00 104.75,239.50"/>
        <lane id="n13_n12_2" index="2" disallow="pedestrian" speed="11.11" length="74.50" width="3.50" shape="108.25,314.00 108.25,239.50"/>
    </edge>
    <edge id="n13_n23" from="n13" to="n23" priority="3">
        <lane id="n13_n23_0" index="0" allow="pedestrian" speed="11.11" length="78.00" width="2.00" shape="126.00,322.00 204.00,322.00"/>
        <lane id="n13_n23_1" index="1" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="126.00,324.75 204.00,324.75"/>
        <lane id="n13_n23_2" index="2" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="126.00,328.25 204.00,328.25"/>
    </edge>
    <edge id="n20_bs" from="n20" to="bs" priority="3">
        <lane id="n20_bs_0" index="0" allow="pedestrian" speed="11.11" length="28.50" width="2.00" shape="204.00,8.00 175.50,8.00"/>
        <lane id="n20_bs_1" index="1" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="204.00,5.25 175.50,5.25"/>
        <lane id="n20_bs_2" index="2" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="204.00,1.75 175.50,1.75"/>
    </edge>
    <edge id="n20_n21" from="n20" to="n21" priority="2">
        <lane id="n20_n21_0" index="0" allow="pedestrian" speed="11.11" length="74.50" width="2.00" shape="228.00,16.00 228.00,90.50"/>
        <lane id="n20_n21_1" index="1" disallow="pedestrian" speed="11.11" length="74.50" width="3.50" shape="225.25,16.00 225.25,90.50"/>
        <lane id="n20_n21_2" index="2" disallow="pedestrian" speed="11.11" length="74.50" width="3.50" shape="221.75,16.00 221.75,90.50"/>
    </edge>
    <edge id="n20_n30" from="n20" to="n30" priority="3">
        <lane id="n20_n30_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="236.00,-8.00 321.00,-8.00"/>
        <lane id="n20_n30_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="236.00,-5.25 321.00,-5.25"/>
        <lane id="n20_n30_2" index="2" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="236.00,-1.75 321.00,-1.75"/>
    </edge>
    <edge id="n21_n11" from="n21" to="n11" priority="3">
        <lane id="n21_n11_0" index="0" allow="pedestrian" speed="11.11" length="78.00" width="2.00" shape="204.00,121.50 126.00,121.50"/>
        <lane id="n21_n11_1" index="1" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="204.00,118.75 126.00,118.75"/>
        <lane id="n21_n11_2" index="2" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="204.00,115.25 126.00,115.25"/>
        <lane id="n21_n11_3" index="3" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="204.00,111.75 126.00,111.75"/>
    </edge>
    <edge id="n21_n20" from="n21" to="n20" priority="2">
        <lane id="n21_n20_0" index="0" allow="pedestrian" speed="11.11" length="74.50" width="2.00" shape="212.00,90.50 212.00,16.00"/>
        <lane id="n21_n20_1" index="1" disallow="pedestrian" speed="11.11" length="74.50" width="3.50" shape="214.75,90.50 214.75,16.00"/>
        <lane id="n21_n20_2" index="2" disallow="pedestrian" speed="11.11" length="74.50" width="3.50" shape="218.25,90.50 218.25,16.00"/>
    </edge>
    <edge id="n21_n22" from="n21" to="n22" priority="2">
        <lane id="n21_n22_0" index="0" allow="pedestrian" speed="11.11" length="71.00" width="2.00" shape="228.00,129.50 228.00,200.50"/>
        <lane id="n21_n22_1" index="1" disallow="pedestrian" speed="11.11" length="71.00" width="3.50" shape="225.25,129.50 225.25,200.50"/>
        <lane id="n21_n22_2" index="2" disallow="pedestrian" speed="11.11" length="71.00" width="3.50" shape="221.75,129.50 221.75,200.50"/>
    </edge>
    <edge id="n21_n31" from="n21" to="n31" priority="3">
        <lane id="n21_n31_0" index="0" allow="pedestrian" speed="11.11" length="78.00" width="2.00" shape="236.00,98.50 314.00,98.50"/>
        <lane id="n21_n31_1" index="1" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="236.00,101.25 314.00,101.25"/>
        <lane id="n21_n31_2" index="2" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="236.00,104.75 314.00,104.75"/>
        <lane id="n21_n31_3" index="3" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="236.00,108.25 314.00,108.25"/>
    </edge>
    <edge id="n22_bn" from="n22" to="bn" priority="3">
        <lane id="n22_bn_0" index="0" allow="pedestrian" speed="11.11" length="28.50" width="2.00" shape="204.00,231.50 175.50,231.50"/>
        <lane id="n22_bn_1" index="1" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="204.00,228.75 175.50,228.75"/>
        <lane id="n22_bn_2" index="2" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="204.00,225.25 175.50,225.25"/>
        <lane id="n22_bn_3" index="3" disallow="pedestrian" speed="11.11" length="28.50" width="3.50" shape="204.00,221.75 175.50,221.75"/>
    </edge>
    <edge id="n22_n21" from="n22" to="n21" priority="2">
        <lane id="n22_n21_0" index="0" allow="pedestrian" speed="11.11" length="71.00" width="2.00" shape="212.00,200.50 212.00,129.50"/>
        <lane id="n22_n21_1" index="1" disallow="pedestrian" speed="11.11" length="71.00" width="3.50" shape="214.75,200.50 214.75,129.50"/>
        <lane id="n22_n21_2" index="2" disallow="pedestrian" speed="11.11" length="71.00" width="3.50" shape="218.25,200.50 218.25,129.50"/>
    </edge>
    <edge id="n22_n23" from="n22" to="n23" priority="2">
        <lane id="n22_n23_0" index="0" allow="pedestrian" speed="11.11" length="74.50" width="2.00" shape="228.00,239.50 228.00,314.00"/>
        <lane id="n22_n23_1" index="1" disallow="pedestrian" speed="11.11" length="74.50" width="3.50" shape="225.25,239.50 225.25,314.00"/>
        <lane id="n22_n23_2" index="2" disallow="pedestrian" speed="11.11" length="74.50" width="3.50" shape="221.75,239.50 221.75,314.00"/>
    </edge>
    <edge id="n22_n32" from="n22" to="n32" priority="3">
        <lane id="n22_n32_0" index="0" allow="pedestrian" speed="11.11" length="78.00" width="2.00" shape="236.00,208.50 314.00,208.50"/>
        <lane id="n22_n32_1" index="1" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="236.00,211.25 314.00,211.25"/>
        <lane id="n22_n32_2" index="2" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="236.00,214.75 314.00,214.75"/>
        <lane id="n22_n32_3" index="3" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="236.00,218.25 314.00,218.25"/>
    </edge>
    <edge id="n23_n13" from="n23" to="n13" priority="3">
        <lane id="n23_n13_0" index="0" allow="pedestrian" speed="11.11" length="78.00" width="2.00" shape="204.00,338.00 126.00,338.00"/>
        <lane id="n23_n13_1" index="1" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="204.00,335.25 126.00,335.25"/>
        <lane id="n23_n13_2" index="2" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="204.00,331.75 126.00,331.75"/>
    </edge>
    <edge id="n23_n22" from="n23" to="n22" priority="2">
        <lane id="n23_n22_0" index="0" allow="pedestrian" speed="11.11" length="74.50" width="2.00" shape="212.00,314.00 212.00,239.50"/>
        <lane id="n23_n22_1" index="1" disallow="pedestrian" speed="11.11" length="74.50" width="3.50" shape="214.75,314.00 214.75,239.50"/>
        <lane id="n23_n22_2" index="2" disallow="pedestrian" speed="11.11" length="74.50" width="3.50" shape="218.25,314.00 218.25,239.50"/>
    </edge>
    <edge id="n23_n33" from="n23" to="n33" priority="3">
        <lane id="n23_n33_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="236.00,322.00 321.00,322.00"/>
        <lane id="n23_n33_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="236.00,324.75 321.00,324.75"/>
        <lane id="n23_n33_2" index="2" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="236.00,328.25 321.00,328.25"/>
    </edge>
    <edge id="n30_n20" from="n30" to="n20" priority="3">
        <lane id="n30_n20_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="321.00,8.00 236.00,8.00"/>
        <lane id="n30_n20_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="321.00,5.25 236.00,5.25"/>
        <lane id="n30_n20_2" index="2" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="321.00,1.75 236.00,1.75"/>
    </edge>
    <edge id="n30_n31" from="n30" to="n31" priority="2">
        <lane id="n30_n31_0" index="0" allow="pedestrian" speed="11.11" length="81.50" width="2.00" shape="338.00,9.00 338.00,90.50"/>
        <lane id="n30_n31_1" index="1" disallow="pedestrian" speed="11.11" length="81.50" width="3.50" shape="335.25,9.00 335.25,90.50"/>
        <lane id="n30_n31_2" index="2" disallow="pedestrian" speed="11.11" length="81.50" width="3.50" shape="331.75,9.00 331.75,90.50"/>
    </edge>
    <edge id="n31_n21" from="n31" to="n21" priority="3">
        <lane id="n31_n21_0" index="0" allow="pedestrian" speed="11.11" length="78.00" width="2.00" shape="314.00,121.50 236.00,121.50"/>
        <lane id="n31_n21_1" index="1" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="314.00,118.75 236.00,118.75"/>
        <lane id="n31_n21_2" index="2" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="314.00,115.25 236.00,115.25"/>
        <lane id="n31_n21_3" index="3" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="314.00,111.75 236.00,111.75"/>
    </edge>
    <edge id="n31_n30" from="n31" to="n30" priority="2">
        <lane id="n31_n30_0" index="0" allow="pedestrian" speed="11.11" length="81.50" width="2.00" shape="322.00,90.50 322.00,9.00"/>
        <lane id="n31_n30_1" index="1" disallow="pedestrian" speed="11.11" length="81.50" width="3.50" shape="324.75,90.50 324.75,9.00"/>
        <lane id="n31_n30_2" index="2" disallow="pedestrian" speed="11.11" length="81.50" width="3.50" shape="328.25,90.50 328.25,9.00"/>
    </edge>
    <edge id="n31_n32" from="n31" to="n32" priority="2">
        <lane id="n31_n32_0" index="0" allow="pedestrian" speed="11.11" length="71.00" width="2.00" shape="338.00,129.50 338.00,200.50"/>
        <lane id="n31_n32_1" index="1" disallow="pedestrian" speed="11.11" length="71.00" width="3.50" shape="335.25,129.50 335.25,200.50"/>
        <lane id="n31_n32_2" index="2" disallow="pedestrian" speed="11.11" length="71.00" width="3.50" shape="331.75,129.50 331.75,200.50"/>
    </edge>
    <edge id="n32_n22" from="n32" to="n22" priority="3">
        <lane id="n32_n22_0" index="0" allow="pedestrian" speed="11.11" length="78.00" width="2.00" shape="314.00,231.50 236.00,231.50"/>
        <lane id="n32_n22_1" index="1" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="314.00,228.75 236.00,228.75"/>
        <lane id="n32_n22_2" index="2" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="314.00,225.25 236.00,225.25"/>
        <lane id="n32_n22_3" index="3" disallow="pedestrian" speed="11.11" length="78.00" width="3.50" shape="314.00,221.75 236.00,221.75"/>
    </edge>
    <edge id="n32_n31" from="n32" to="n31" priority="2">
        <lane id="n32_n31_0" index="0" allow="pedestrian" speed="11.11" length="71.00" width="2.00" shape="322.00,200.50 322.00,129.50"/>
        <lane id="n32_n31_1" index="1" disallow="pedestrian" speed="11.11" length="71.00" width="3.50" shape="324.75,200.50 324.75,129.50"/>
        <lane id="n32_n31_2" index="2" disallow="pedestrian" speed="11.11" length="71.00" width="3.50" shape="328.25,200.50 328.25,129.50"/>
    </edge>
    <edge id="n32_n33" from="n32" to="n33" priority="2">
        <lane id="n32_n33_0" index="0" allow="pedestrian" speed="11.11" length="81.50" width="2.00" shape="338.00,239.50 338.00,321.00"/>
        <lane id="n32_n33_1" index="1" disallow="pedestrian" speed="11.11" length="81.50" width="3.50" shape="335.25,239.50 335.25,321.00"/>
        <lane id="n32_n33_2" index="2" disallow="pedestrian" speed="11.11" length="81.50" width="3.50" shape="331.75,239.50 331.75,321.00"/>
    </edge>
    <edge id="n33_n23" from="n33" to="n23" priority="3">
        <lane id="n33_n23_0" index="0" allow="pedestrian" speed="11.11" length="85.00" width="2.00" shape="321.00,338.00 236.00,338.00"/>
        <lane id="n33_n23_1" index="1" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="321.00,335.25 236.00,335.25"/>
        <lane id="n33_n23_2" index="2" disallow="pedestrian" speed="11.11" length="85.00" width="3.50" shape="321.00,331.75 236.00,331.75"/>
    </edge>
    <edge id="n33_n32" from="n33" to="n32" priority="2">
        <lane id="n33_n32_0" index="0" allow="pedestrian" speed="11.11" length="81.50" width="2.00" shape="322.00,321.00 322.00,239.50"/>
        <lane id="n33_n32_1" index="1" disallow="pedestrian" speed="11.11" length="81.50" width="3.50" shape="324.75,321.00 324.75,239.50"/>
        <lane id="n33_n32_2" index="2" disallow="pedestrian" speed="11.11" length="81.50" width="3.50" shape="328.25,321.00 328.25,239.50"/>
    </edge>

    <tlLogic id="n11" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGGGgrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGGgrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrr"/>
        <phase duration="36" state="gGGgrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="n12" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGGGgrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGGgrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrr"/>
        <phase duration="36" state="gGGgrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="n21" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGGGgrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGGgrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrr"/>
        <phase duration="36" state="gGGgrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="n22" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGGGgrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGGgrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrr"/>
        <phase duration="36" state="gGGgrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="bn" type="priority" x="165.00" y="220.00" incLanes="n22_bn_0 n22_bn_1 n22_bn_2 n22_bn_3 bs_bn_0 n12_bn_0 n12_bn_1 n12_bn_2 n12_bn_3 :bn_w1_0 :bn_w2_0 :bn_w0_0" intLanes=":bn_0_0 :bn_0_1 :bn_0_2 :bn_11_0 :bn_4_0 :bn_5_0 :bn_5_1 :bn_12_0 :bn_8_0 :bn_8_1 :bn_8_2 :bn_c0_0 :bn_c1_0 :bn_c2_0" shape="175.50,232.50 175.50,207.50 173.36,207.31 171.61,206.72 170.25,205.75 169.28,204.39 168.69,202.64 168.50,200.50 161.50,200.50 161.31,202.64 160.72,204.39 159.75,205.75 158.39,206.72 156.64,207.31 154.50,207.50 154.50,232.50" radius="7.00">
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
    <junction id="bs" type="priority" x="165.00" y="0.00" incLanes="bn_bs_0 n20_bs_0 n20_bs_1 n20_bs_2 n10_bs_0 n10_bs_1 n10_bs_2 :bs_w0_0 :bs_w1_0 :bs_w2_0" intLanes=":bs_0_0 :bs_1_0 :bs_8_0 :bs_3_0 :bs_3_1 :bs_5_0 :bs_5_1 :bs_9_0 :bs_c0_0 :bs_c1_0 :bs_c2_0" shape="161.50,16.00 168.50,16.00 168.69,13.86 169.28,12.11 170.25,10.75 171.61,9.78 173.36,9.19 175.50,9.00 175.50,-9.00 154.50,-9.00 154.50,9.00 156.64,9.19 158.39,9.78 159.75,10.75 160.72,12.11 161.31,13.86" radius="7.00">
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
    <junction id="n00" type="priority" x="0.00" y="0.00" incLanes="n01_n00_0 n01_n00_1 n01_n00_2 n10_n00_0 n10_n00_1 n10_n00_2 :n00_w1_0" intLanes=":n00_0_0 :n00_0_1 :n00_2_0 :n00_4_0 :n00_c0_0" shape="-9.00,9.00 9.00,9.00 9.00,-9.00 3.50,-8.50 -1.00,-7.00 -4.50,-4.50 -7.00,-1.00 -8.50,3.50" radius="7.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="n01" type="priority" x="0.00" y="110.00" incLanes="n02_n01_0 n02_n01_1 n02_n01_2 n11_n01_0 n11_n01_1 n11_n01_2 n11_n01_3 n00_n01_0 n00_n01_1 n00_n01_2 :n01_w1_0 :n01_w2_0 :n01_w0_0" intLanes=":n01_0_0 :n01_0_1 :n01_2_0 :n01_2_1 :n01_11_0 :n01_11_1 :n01_6_0 :n01_7_0 :n01_7_1 :n01_9_0 :n01_9_1 :n01_c0_0 :n01_c1_0 :n01_c2_0" shape="-9.00,129.50 9.00,129.50 9.19,127.36 9.78,125.61 10.75,124.25 12.11,123.28 13.86,122.69 16.00,122.50 16.00,97.50 13.86,97.31 12.11,96.72 10.75,95.75 9.78,94.39 9.19,92.64 9.00,90.50 -9.00,90.50" radius="7.00">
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
    <junction id="n02" type="priority" x="0.00" y="220.00" incLanes="n03_n02_0 n03_n02_1 n03_n02_2 n12_n02_0 n12_n02_1 n12_n02_2 n12_n02_3 n01_n02_0 n01_n02_1 n01_n02_2 :n02_w1_0 :n02_w2_0 :n02_w0_0" intLanes=":n02_0_0 :n02_0_1 :n02_2_0 :n02_2_1 :n02_11_0 :n02_11_1 :n02_6_0 :n02_7_0 :n02_7_1 :n02_9_0 :n02_9_1 :n02_c0_0 :n02_c1_0 :n02_c2_0" shape="-9.00,239.50 9.00,239.50 9.19,237.36 9.78,235.61 10.75,234.25 12.11,233.28 13.86,232.69 16.00,232.50 16.00,207.50 13.86,207.31 12.11,206.72 10.75,205.75 9.78,204.39 9.19,202.64 9.00,200.50 -9.00,200.50" radius="7.00">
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
    <junction id="n03" type="priority" x="0.00" y="330.00" incLanes="n13_n03_0 n13_n03_1 n13_n03_2 n02_n03_0 n02_n03_1 n02_n03_2 :n03_w1_0" intLanes=":n03_0_0 :n03_0_1 :n03_2_0 :n03_2_1 :n03_c0_0" shape="9.00,339.00 9.00,321.00 -9.00,321.00 -8.50,326.50 -7.00,331.00 -4.50,334.50 -1.00,337.00 3.50,338.50" radius="7.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="n10" type="priority" x="110.00" y="0.00" incLanes="n11_n10_0 n11_n10_1 n11_n10_2 bs_n10_0 bs_n10_1 bs_n10_2 n00_n10_0 n00_n10_1 n00_n10_2 :n10_w1_0 :n10_w2_0 :n10_w0_0" intLanes=":n10_0_0 :n10_1_0 :n10_8_0 :n10_3_0 :n10_3_1 :n10_5_0 :n10_5_1 :n10_9_0 :n10_c0_0 :n10_c1_0 :n10_c2_0" shape="101.00,16.00 119.00,16.00 119.19,13.86 119.78,12.11 120.75,10.75 122.11,9.78 123.86,9.19 126.00,9.00 126.00,-9.00 94.00,-9.00 94.00,9.00 96.14,9.19 97.89,9.78 99.25,10.75 100.22,12.11 100.81,13.86" radius="7.00">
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
    <junction id="n11" type="traffic_light" x="110.00" y="110.00" incLanes="n12_n11_0 n12_n11_1 n12_n11_2 n21_n11_0 n21_n11_1 n21_n11_2 n21_n11_3 n10_n11_0 n10_n11_1 n10_n11_2 n01_n11_0 n01_n11_1 n01_n11_2 n01_n11_3 :n11_w1_0 :n11_w2_0 :n11_w3_0 :n11_w0_0" intLanes=":n11_18_0 :n11_1_0 :n11_1_1 :n11_19_0 :n11_20_0 :n11_5_0 :n11_5_1 :n11_5_2 :n11_21_0 :n11_22_0 :n11_10_0 :n11_10_1 :n11_23_0 :n11_24_0 :n11_14_0 :n11_14_1 :n11_14_2 :n11_25_0 :n11_c0_0 :n11_c1_0 :n11_c2_0 :n11_c3_0" shape="101.00,129.50 119.00,129.50 119.19,127.36 119.78,125.61 120.75,124.25 122.11,123.28 123.86,122.69 126.00,122.50 126.00,97.50 123.86,97.31 122.11,96.72 120.75,95.75 119.78,94.39 119.19,92.64 119.00,90.50 101.00,90.50 100.81,92.64 100.22,94.39 99.25,95.75 97.89,96.72 96.14,97.31 94.00,97.50 94.00,122.50 96.14,122.69 97.89,123.28 99.25,124.25 100.22,125.61 100.81,127.36" radius="7.00">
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
    <junction id="n12" type="traffic_light" x="110.00" y="220.00" incLanes="n13_n12_0 n13_n12_1 n13_n12_2 bn_n12_0 bn_n12_1 bn_n12_2 bn_n12_3 n11_n12_0 n11_n12_1 n11_n12_2 n02_n12_0 n02_n12_1 n02_n12_2 n02_n12_3 :n12_w1_0 :n12_w2_0 :n12_w3_0 :n12_w0_0" intLanes=":n12_18_0 :n12_1_0 :n12_1_1 :n12_19_0 :n12_20_0 :n12_5_0 :n12_5_1 :n12_5_2 :n12_21_0 :n12_22_0 :n12_10_0 :n12_10_1 :n12_23_0 :n12_24_0 :n12_14_0 :n12_14_1 :n12_14_2 :n12_25_0 :n12_c0_0 :n12_c1_0 :n12_c2_0 :n12_c3_0" shape="101.00,239.50 119.00,239.50 119.19,237.36 119.78,235.61 120.75,234.25 122.11,233.28 123.86,232.69 126.00,232.50 126.00,207.50 123.86,207.31 122.11,206.72 120.75,205.75 119.78,204.39 119.19,202.64 119.00,200.50 101.00,200.50 100.81,202.64 100.22,204.39 99.25,205.75 97.89,206.72 96.14,207.31 94.00,207.50 94.00,232.50 96.14,232.69 97.89,233.28 99.25,234.25 100.22,235.61 100.81,237.36" radius="7.00">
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
    <junction id="n13" type="priority" x="110.00" y="330.00" incLanes="n23_n13_0 n23_n13_1 n23_n13_2 n12_n13_0 n12_n13_1 n12_n13_2 n03_n13_0 n03_n13_1 n03_n13_2 :n13_w1_0 :n13_w2_0 :n13_w0_0" intLanes=":n13_0_0 :n13_0_1 :n13_8_0 :n13_3_0 :n13_4_0 :n13_9_0 :n13_6_0 :n13_6_1 :n13_c0_0 :n13_c1_0 :n13_c2_0" shape="126.00,339.00 126.00,321.00 123.86,320.81 122.11,320.22 120.75,319.25 119.78,317.89 119.19,316.14 119.00,314.00 101.00,314.00 100.81,316.14 100.22,317.89 99.25,319.25 97.89,320.22 96.14,320.81 94.00,321.00 94.00,339.00" radius="7.00">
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
    <junction id="n20" type="priority" x="220.00" y="0.00" incLanes="n21_n20_0 n21_n20_1 n21_n20_2 n30_n20_0 n30_n20_1 n30_n20_2 bs_n20_0 bs_n20_1 bs_n20_2 :n20_w1_0 :n20_w2_0 :n20_w0_0" intLanes=":n20_0_0 :n20_1_0 :n20_8_0 :n20_3_0 :n20_3_1 :n20_5_0 :n20_5_1 :n20_9_0 :n20_c0_0 :n20_c1_0 :n20_c2_0" shape="211.00,16.00 229.00,16.00 229.19,13.86 229.78,12.11 230.75,10.75 232.11,9.78 233.86,9.19 236.00,9.00 236.00,-9.00 204.00,-9.00 204.00,9.00 206.14,9.19 207.89,9.78 209.25,10.75 210.22,12.11 210.81,13.86" radius="7.00">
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
    <junction id="n21" type="traffic_light" x="220.00" y="110.00" incLanes="n22_n21_0 n22_n21_1 n22_n21_2 n31_n21_0 n31_n21_1 n31_n21_2 n31_n21_3 n20_n21_0 n20_n21_1 n20_n21_2 n11_n21_0 n11_n21_1 n11_n21_2 n11_n21_3 :n21_w1_0 :n21_w2_0 :n21_w3_0 :n21_w0_0" intLanes=":n21_18_0 :n21_1_0 :n21_1_1 :n21_19_0 :n21_20_0 :n21_5_0 :n21_5_1 :n21_5_2 :n21_21_0 :n21_22_0 :n21_10_0 :n21_10_1 :n21_23_0 :n21_24_0 :n21_14_0 :n21_14_1 :n21_14_2 :n21_25_0 :n21_c0_0 :n21_c1_0 :n21_c2_0 :n21_c3_0" shape="211.00,129.50 229.00,129.50 229.19,127.36 229.78,125.61 230.75,124.25 232.11,123.28 233.86,122.69 236.00,122.50 236.00,97.50 233.86,97.31 232.11,96.72 230.75,95.75 229.78,94.39 229.19,92.64 229.00,90.50 211.00,90.50 210.81,92.64 210.22,94.39 209.25,95.75 207.89,96.72 206.14,97.31 204.00,97.50 204.00,122.50 206.14,122.69 207.89,123.28 209.25,124.25 210.22,125.61 210.81,127.36" radius="7.00">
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
    <junction id="n22" type="traffic_light" x="220.00" y="220.00" incLanes="n23_n22_0 n23_n22_1 n23_n22_2 n32_n22_0 n32_n22_1 n32_n22_2 n32_n22_3 n21_n22_0 n21_n22_1 n21_n22_2 bn_n22_0 bn_n22_1 bn_n22_2 bn_n22_3 :n22_w1_0 :n22_w2_0 :n22_w3_0 :n22_w0_0" intLanes=":n22_18_0 :n22_1_0 :n22_1_1 :n22_19_0 :n22_20_0 :n22_5_0 :n22_5_1 :n22_5_2 :n22_21_0 :n22_22_0 :n22_10_0 :n22_10_1 :n22_23_0 :n22_24_0 :n22_14_0 :n22_14_1 :n22_14_2 :n22_25_0 :n22_c0_0 :n22_c1_0 :n22_c2_0 :n22_c3_0" shape="211.00,239.50 229.00,239.50 229.19,237.36 229.78,235.61 230.75,234.25 232.11,233.28 233.86,232.69 236.00,232.50 236.00,207.50 233.86,207.31 232.11,206.72 230.75,205.75 229.78,204.39 229.19,202.64 229.00,200.50 211.00,200.50 210.81,202.64 210.22,204.39 209.25,205.75 207.89,206.72 206.14,207.31 204.00,207.50 204.00,232.50 206.14,232.69 207.89,233.28 209.25,234.25 210.22,235.61 210.81,237.36" radius="7.00">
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
    <junction id="n23" type="priority" x="220.00" y="330.00" incLanes="n33_n23_0 n33_n23_1 n33_n23_2 n22_n23_0 n22_n23_1 n22_n23_2 n13_n23_0 n13_n23_1 n13_n23_2 :n23_w1_0 :n23_w2_0 :n23_w0_0" intLanes=":n23_0_0 :n23_0_1 :n23_8_0 :n23_3_0 :n23_4_0 :n23_9_0 :n23_6_0 :n23_6_1 :n23_c0_0 :n23_c1_0 :n23_c2_0" shape="236.00,339.00 236.00,321.00 233.86,320.81 232.11,320.22 230.75,319.25 229.78,317.89 229.19,316.14 229.00,314.00 211.00,314.00 210.81,316.14 210.22,317.89 209.25,319.25 207.89,320.22 206.14,320.81 204.00,321.00 204.00,339.00" radius="7.00">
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
    <junction id="n30" type="priority" x="330.00" y="0.00" incLanes="n31_n30_0 n31_n30_1 n31_n30_2 n20_n30_0 n20_n30_1 n20_n30_2 :n30_w1_0" intLanes=":n30_0_0 :n30_0_1 :n30_2_0 :n30_2_1 :n30_c0_0" shape="321.00,9.00 339.00,9.00 338.50,3.50 337.00,-1.00 334.50,-4.50 331.00,-7.00 326.50,-8.50 321.00,-9.00" radius="7.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="n31" type="priority" x="330.00" y="110.00" incLanes="n32_n31_0 n32_n31_1 n32_n31_2 n30_n31_0 n30_n31_1 n30_n31_2 n21_n31_0 n21_n31_1 n21_n31_2 n21_n31_3 :n31_w1_0 :n31_w2_0 :n31_w0_0" intLanes=":n31_0_0 :n31_0_1 :n31_2_0 :n31_2_1 :n31_4_0 :n31_4_1 :n31_6_0 :n31_6_1 :n31_11_0 :n31_11_1 :n31_10_0 :n31_c0_0 :n31_c1_0 :n31_c2_0" shape="321.00,129.50 339.00,129.50 339.00,90.50 321.00,90.50 320.81,92.64 320.22,94.39 319.25,95.75 317.89,96.72 316.14,97.31 314.00,97.50 314.00,122.50 316.14,122.69 317.89,123.28 319.25,124.25 320.22,125.61 320.81,127.36" radius="7.00">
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
    <junction id="n32" type="priority" x="330.00" y="220.00" incLanes="n33_n32_0 n33_n32_1 n33_n32_2 n31_n32_0 n31_n32_1 n31_n32_2 n22_n32_0 n22_n32_1 n22_n32_2 n22_n32_3 :n32_w1_0 :n32_w2_0 :n32_w0_0" intLanes=":n32_0_0 :n32_0_1 :n32_2_0 :n32_2_1 :n32_4_0 :n32_4_1 :n32_6_0 :n32_6_1 :n32_11_0 :n32_11_1 :n32_10_0 :n32_c0_0 :n32_c1_0 :n32_c2_0" shape="321.00,239.50 339.00,239.50 339.00,200.50 321.00,200.50 320.81,202.64 320.22,204.39 319.25,205.75 317.89,206.72 316.14,207.31 314.00,207.50 314.00,232.50 316.14,232.69 317.89,233.28 319.25,234.25 320.22,235.61 320.81,237.36" radius="7.00">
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
    <junction id="n33" type="priority" x="330.00" y="330.00" incLanes="n32_n33_0 n32_n33_1 n32_n33_2 n23_n33_0 n23_n33_1 n23_n33_2 :n33_w1_0" intLanes=":n33_0_0 :n33_0_1 :n33_2_0 :n33_4_0 :n33_c0_0" shape="339.00,321.00 321.00,321.00 321.00,339.00 326.50,338.50 331.00,337.00 334.50,334.50 337.00,331.00 338.50,326.50" radius="7.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>

    <junction id=":bn_11_0" type="internal" x="171.96" y="220.87" incLanes=":bn_3_0 n12_bn_1 n12_bn_2 n12_bn_3" intLanes=":bn_5_0 :bn_5_1 :bn_7_0 :bn_8_0 :bn_8_1 :bn_8_2 :bn_c0_0 :bn_c1_0"/>
    <junction id=":bn_12_0" type="internal" x="162.79" y="204.48" incLanes=":bn_7_0" intLanes=":bn_3_0 :bn_c1_0 :bn_c2_0"/>
    <junction id=":bs_8_0" type="internal" x="167.21" y="12.02" incLanes=":bs_2_0" intLanes=":bs_7_0 :bs_c0_0 :bs_c1_0"/>
    <junction id=":bs_9_0" type="internal" x="158.70" y="-0.88" incLanes=":bs_7_0 n20_bs_1 n20_bs_2" intLanes=":bs_1_0 :bs_2_0 :bs_3_0 :bs_3_1 :bs_c0_0 :bs_c2_0"/>
    <junction id=":n00_4_0" type="internal" x="2.70" y="5.00" incLanes=":n00_2_1" intLanes=":n00_c0_0"/>
    <junction id=":n01_11_0" type="internal" x="5.82" y="125.50" incLanes=":n01_4_0" intLanes=":n01_9_0 :n01_9_1 :n01_c0_0 :n01_c1_0"/>
    <junction id=":n01_11_1" type="internal" x="2.32" y="125.50" incLanes=":n01_4_1" intLanes=":n01_9_0 :n01_9_1 :n01_c0_0 :n01_c1_0"/>
    <junction id=":n02_11_0" type="internal" x="5.82" y="235.50" incLanes=":n02_4_0" intLanes=":n02_9_0 :n02_9_1 :n02_c0_0 :n02_c1_0"/>
    <junction id=":n02_11_1" type="internal" x="2.32" y="235.50" incLanes=":n02_4_1" intLanes=":n02_9_0 :n02_9_1 :n02_c0_0 :n02_c1_0"/>
    <junction id=":n10_8_0" type="internal" x="115.82" y="12.00" incLanes=":n10_2_0" intLanes=":n10_c0_0 :n10_c1_0"/>
    <junction id=":n10_9_0" type="internal" x="100.01" y="-0.89" incLanes=":n10_7_0 bs_n10_1 bs_n10_2" intLanes=":n10_1_0 :n10_3_0 :n10_3_1 :n10_c0_0 :n10_c2_0"/>
    <junction id=":n11_18_0" type="internal" x="98.00" y="119.32" incLanes=":n11_0_0" intLanes=":n11_5_0 :n11_5_1 :n11_5_2 :n11_12_0 :n11_c0_0 :n11_c3_0"/>
    <junction id=":n11_19_0" type="internal" x="109.11" y="122.32" incLanes=":n11_3_0 n10_n11_1 n10_n11_2" intLanes=":n11_5_0 :n11_5_1 :n11_5_2 :n11_8_0 :n11_9_0 :n11_10_0 :n11_10_1 :n11_14_0 :n11_14_1 :n11_14_2 :n11_17_0 :n11_c0_0 :n11_c1_0"/>
    <junction id=":n11_20_0" type="internal" x="115.82" y="125.50" incLanes=":n11_4_0" intLanes=":n11_10_0 :n11_10_1 :n11_17_0 :n11_c0_0 :n11_c1_0"/>
    <junction id=":n11_21_0" type="internal" x="120.95" y="110.89" incLanes=":n11_8_0 n01_n11_1 n01_n11_2 n01_n11_3" intLanes=":n11_1_0 :n11_1_1 :n11_3_0 :n11_10_0 :n11_10_1 :n11_12_0 :n11_13_0 :n11_14_0 :n11_14_1 :n11_14_2 :n11_c1_0 :n11_c2_0"/>
    <junction id=":n11_22_0" type="internal" x="122.00" y="100.68" incLanes=":n11_9_0" intLanes=":n11_3_0 :n11_14_0 :n11_14_1 :n11_14_2 :n11_c1_0 :n11_c2_0"/>
    <junction id=":n11_23_0" type="internal" x="110.89" y="97.68" incLanes=":n11_12_0 n12_n11_1 n12_n11_2" intLanes=":n11_0_0 :n11_1_0 :n11_1_1 :n11_5_0 :n11_5_1 :n11_5_2 :n11_8_0 :n11_14_0 :n11_14_1 :n11_14_2 :n11_17_0 :n11_c2_0 :n11_c3_0"/>
    <junction id=":n11_24_0" type="internal" x="104.18" y="94.50" incLanes=":n11_13_0" intLanes=":n11_1_0 :n11_1_1 :n11_8_0 :n11_c2_0 :n11_c3_0"/>
    <junction id=":n11_25_0" type="internal" x="99.05" y="109.11" incLanes=":n11_17_0 n21_n11_1 n21_n11_2 n21_n11_3" intLanes=":n11_1_0 :n11_1_1 :n11_3_0 :n11_4_0 :n11_5_0 :n11_5_1 :n11_5_2 :n11_10_0 :n11_10_1 :n11_12_0 :n11_c0_0 :n11_c3_0"/>
    <junction id=":n12_18_0" type="internal" x="98.00" y="229.32" incLanes=":n12_0_0" intLanes=":n12_5_0 :n12_5_1 :n12_5_2 :n12_12_0 :n12_c0_0 :n12_c3_0"/>
    <junction id=":n12_19_0" type="internal" x="109.11" y="232.32" incLanes=":n12_3_0 n11_n12_1 n11_n12_2" intLanes=":n12_5_0 :n12_5_1 :n12_5_2 :n12_8_0 :n12_9_0 :n12_10_0 :n12_10_1 :n12_14_0 :n12_14_1 :n12_14_2 :n12_17_0 :n12_c0_0 :n12_c1_0"/>
    <junction id=":n12_20_0" type="internal" x="115.82" y="235.50" incLanes=":n12_4_0" intLanes=":n12_10_0 :n12_10_1 :n12_17_0 :n12_c0_0 :n12_c1_0"/>
    <junction id=":n12_21_0" type="internal" x="120.95" y="220.89" incLanes=":n12_8_0 n02_n12_1 n02_n12_2 n02_n12_3" intLanes=":n12_1_0 :n12_1_1 :n12_3_0 :n12_10_0 :n12_10_1 :n12_12_0 :n12_13_0 :n12_14_0 :n12_14_1 :n12_14_2 :n12_c1_0 :n12_c2_0"/>
    <junction id=":n12_22_0" type="internal" x="122.00" y="210.68" incLanes=":n12_9_0" intLanes=":n12_3_0 :n12_14_0 :n12_14_1 :n12_14_2 :n12_c1_0 :n12_c2_0"/>
    <junction id=":n12_23_0" type="internal" x="110.89" y="207.68" incLanes=":n12_12_0 n13_n12_1 n13_n12_2" intLanes=":n12_0_0 :n12_1_0 :n12_1_1 :n12_5_0 :n12_5_1 :n12_5_2 :n12_8_0 :n12_14_0 :n12_14_1 :n12_14_2 :n12_17_0 :n12_c2_0 :n12_c3_0"/>
    <junction id=":n12_24_0" type="internal" x="104.18" y="204.50" incLanes=":n12_13_0" intLanes=":n12_1_0 :n12_1_1 :n12_8_0 :n12_c2_0 :n12_c3_0"/>
    <junction id=":n12_25_0" type="internal" x="99.05" y="219.11" incLanes=":n12_17_0 bn_n12_1 bn_n12_2 bn_n12_3" intLanes=":n12_1_0 :n12_1_1 :n12_3_0 :n12_4_0 :n12_5_0 :n12_5_1 :n12_5_2 :n12_10_0 :n12_10_1 :n12_12_0 :n12_c0_0 :n12_c3_0"/>
    <junction id=":n13_8_0" type="internal" x="119.99" y="330.89" incLanes=":n13_2_0 n03_n13_1 n03_n13_2" intLanes=":n13_4_0 :n13_6_0 :n13_6_1 :n13_c0_0 :n13_c1_0"/>
    <junction id=":n13_9_0" type="internal" x="104.18" y="318.00" incLanes=":n13_5_0" intLanes=":n13_c1_0 :n13_c2_0"/>
    <junction id=":n20_8_0" type="internal" x="225.82" y="12.00" incLanes=":n20_2_0" intLanes=":n20_c0_0 :n20_c1_0"/>
    <junction id=":n20_9_0" type="internal" x="210.01" y="-0.89" incLanes=":n20_7_0 n30_n20_1 n30_n20_2" intLanes=":n20_1_0 :n20_3_0 :n20_3_1 :n20_c0_0 :n20_c2_0"/>
    <junction id=":n21_18_0" type="internal" x="208.00" y="119.32" incLanes=":n21_0_0" intLanes=":n21_5_0 :n21_5_1 :n21_5_2 :n21_12_0 :n21_c0_0 :n21_c3_0"/>
    <junction id=":n21_19_0" type="internal" x="219.11" y="122.32" incLanes=":n21_3_0 n20_n21_1 n20_n21_2" intLanes=":n21_5_0 :n21_5_1 :n21_5_2 :n21_8_0 :n21_9_0 :n21_10_0 :n21_10_1 :n21_14_0 :n21_14_1 :n21_14_2 :n21_17_0 :n21_c0_0 :n21_c1_0"/>
    <junction id=":n21_20_0" type="internal" x="225.82" y="125.50" incLanes=":n21_4_0" intLanes=":n21_10_0 :n21_10_1 :n21_17_0 :n21_c0_0 :n21_c1_0"/>
    <junction id=":n21_21_0" type="internal" x="230.95" y="110.89" incLanes=":n21_8_0 n11_n21_1 n11_n21_2 n11_n21_3" intLanes=":n21_1_0 :n21_1_1 :n21_3_0 :n21_10_0 :n21_10_1 :n21_12_0 :n21_13_0 :n21_14_0 :n21_14_1 :n21_14_2 :n21_c1_0 :n21_c2_0"/>
    <junction id=":n21_22_0" type="internal" x="232.00" y="100.68" incLanes=":n21_9_0" intLanes=":n21_3_0 :n21_14_0 :n21_14_1 :n21_14_2 :n21_c1_0 :n21_c2_0"/>
    <junction id=":n21_23_0" type="internal" x="220.89" y="97.68" incLanes=":n21_12_0 n22_n21_1 n22_n21_2" intLanes=":n21_0_0 :n21_1_0 :n21_1_1 :n21_5_0 :n21_5_1 :n21_5_2 :n21_8_0 :n21_14_0 :n21_14_1 :n21_14_2 :n21_17_0 :n21_c2_0 :n21_c3_0"/>
    <junction id=":n21_24_0" type="internal" x="214.18" y="94.50" incLanes=":n21_13_0" intLanes=":n21_1_0 :n21_1_1 :n21_8_0 :n21_c2_0 :n21_c3_0"/>
    <junction id=":n21_25_0" type="internal" x="209.05" y="109.11" incLanes=":n21_17_0 n31_n21_1 n31_n21_2 n31_n21_3" intLanes=":n21_1_0 :n21_1_1 :n21_3_0 :n21_4_0 :n21_5_0 :n21_5_1 :n21_5_2 :n21_10_0 :n21_10_1 :n21_12_0 :n21_c0_0 :n21_c3_0"/>
    <junction id=":n22_18_0" type="internal" x="208.00" y="229.32" incLanes=":n22_0_0" intLanes=":n22_5_0 :n22_5_1 :n22_5_2 :n22_12_0 :n22_c0_0 :n22_c3_0"/>
    <junction id=":n22_19_0" type="internal" x="219.11" y="232.32" incLanes=":n22_3_0 n21_n22_1 n21_n22_2" intLanes=":n22_5_0 :n22_5_1 :n22_5_2 :n22_8_0 :n22_9_0 :n22_10_0 :n22_10_1 :n22_14_0 :n22_14_1 :n22_14_2 :n22_17_0 :n22_c0_0 :n22_c1_0"/>
    <junction id=":n22_20_0" type="internal" x="225.82" y="235.50" incLanes=":n22_4_0" intLanes=":n22_10_0 :n22_10_1 :n22_17_0 :n22_c0_0 :n22_c1_0"/>
    <junction id=":n22_21_0" type="internal" x="230.95" y="220.89" incLanes=":n22_8_0 bn_n22_1 bn_n22_2 bn_n22_3" intLanes=":n22_1_0 :n22_1_1 :n22_3_0 :n22_10_0 :n22_10_1 :n22_12_0 :n22_13_0 :n22_14_0 :n22_14_1 :n22_14_2 :n22_c1_0 :n22_c2_0"/>
    <junction id=":n22_22_0" type="internal" x="232.00" y="210.68" incLanes=":n22_9_0" intLanes=":n22_3_0 :n22_14_0 :n22_14_1 :n22_14_2 :n22_c1_0 :n22_c2_0"/>
    <junction id=":n22_23_0" type="internal" x="220.89" y="207.68" incLanes=":n22_12_0 n23_n22_1 n23_n22_2" intLanes=":n22_0_0 :n22_1_0 :n22_1_1 :n22_5_0 :n22_5_1 :n22_5_2 :n22_8_0 :n22_14_0 :n22_14_1 :n22_14_2 :n22_17_0 :n22_c2_0 :n22_c3_0"/>
    <junction id=":n22_24_0" type="internal" x="214.18" y="204.50" incLanes=":n22_13_0" intLanes=":n22_1_0 :n22_1_1 :n22_8_0 :n22_c2_0 :n22_c3_0"/>
    <junction id=":n22_25_0" type="internal" x="209.05" y="219.11" incLanes=":n22_17_0 n32_n22_1 n32_n22_2 n32_n22_3" intLanes=":n22_1_0 :n22_1_1 :n22_3_0 :n22_4_0 :n22_5_0 :n22_5_1 :n22_5_2 :n22_10_0 :n22_10_1 :n22_12_0 :n22_c0_0 :n22_c3_0"/>
    <junction id=":n23_8_0" type="internal" x="229.99" y="330.89" incLanes=":n23_2_0 n13_n23_1 n13_n23_2" intLanes=":n23_4_0 :n23_6_0 :n23_6_1 :n23_c0_0 :n23_c1_0"/>
    <junction id=":n23_9_0" type="internal" x="214.18" y="318.00" incLanes=":n23_5_0" intLanes=":n23_c1_0 :n23_c2_0"/>
    <junction id=":n31_11_0" type="internal" x="324.18" y="94.50" incLanes=":n31_8_0" intLanes=":n31_2_0 :n31_2_1 :n31_c1_0 :n31_c2_0"/>
    <junction id=":n31_11_1" type="internal" x="327.68" y="94.50" incLanes=":n31_8_1" intLanes=":n31_2_0 :n31_2_1 :n31_c1_0 :n31_c2_0"/>
    <junction id=":n32_11_0" type="internal" x="324.18" y="204.50" incLanes=":n32_8_0" intLanes=":n32_2_0 :n32_2_1 :n32_c1_0 :n32_c2_0"/>
    <junction id=":n32_11_1" type="internal" x="327.68" y="204.50" incLanes=":n32_8_1" intLanes=":n32_2_0 :n32_2_1 :n32_c1_0 :n32_c2_0"/>
    <junction id=":n33_4_0" type="internal" x="327.30" y="325.00" incLanes=":n33_2_1" intLanes=":n33_c0_0"/>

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
    <connection from="n00_n01" to="n01_n11" fromLane="1" toLane="1" via=":n01_7_0" dir="r" state="m"/>
    <connection from="n00_n01" to="n01_n11" fromLane="2" toLane="2" via=":n01_7_1" dir="r" state="m"/>
    <connection from="n00_n01" to="n01_n02" fromLane="2" toLane="1" via=":n01_9_0" dir="s" state="m"/>
    <connection from="n00_n01" to="n01_n02" fromLane="2" toLane="2" via=":n01_9_1" dir="s" state="m"/>
    <connection from="n00_n10" to="n10_bs" fromLane="1" toLane="1" via=":n10_5_0" dir="s" state="M"/>
    <connection from="n00_n10" to="n10_bs" fromLane="2" toLane="2" via=":n10_5_1" dir="s" state="M"/>
    <connection from="n00_n10" to="n10_n11" fromLane="2" toLane="2" via=":n10_7_0" dir="l" state="m"/>
    <connection from="n01_n00" to="n00_n10" fromLane="1" toLane="1" via=":n00_0_0" dir="l" state="M"/>
    <connection from="n01_n00" to="n00_n10" fromLane="2" toLane="2" via=":n00_0_1" dir="l" state="M"/>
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
    <connection from="n02_n03" to="n03_n13" fromLane="1" toLane="1" via=":n03_2_0" dir="r" state="m"/>
    <connection from="n02_n03" to="n03_n13" fromLane="2" toLane="2" via=":n03_2_1" dir="r" state="m"/>
    <connection from="n02_n12" to="n12_n11" fromLane="1" toLane="1" via=":n12_13_0" tl="n12" linkIndex="13" dir="r" state="o"/>
    <connection from="n02_n12" to="n12_bn" fromLane="1" toLane="1" via=":n12_14_0" tl="n12" linkIndex="14" dir="s" state="o"/>
    <connection from="n02_n12" to="n12_bn" fromLane="2" toLane="2" via=":n12_14_1" tl="n12" linkIndex="15" dir="s" state="o"/>
    <connection from="n02_n12" to="n12_bn" fromLane="3" toLane="3" via=":n12_14_2" tl="n12" linkIndex="16" dir="s" state="o"/>
    <connection from="n02_n12" to="n12_n13" fromLane="3" toLane="2" via=":n12_17_0" tl="n12" linkIndex="17" dir="l" state="o"/>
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
    <connection from="n10_n00" to="n00_n01" fromLane="1" toLane="1" via=":n00_2_0" dir="r" state="m"/>
    <connection from="n10_n00" to="n00_n01" fromLane="2" toLane="2" via=":n00_2_1" dir="r" state="m"/>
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
    <connection from="n13_n03" to="n03_n02" fromLane="1" toLane="1" via=":n03_0_0" dir="l" state="M"/>
    <connection from="n13_n03" to="n03_n02" fromLane="2" toLane="2" via=":n03_0_1" dir="l" state="M"/>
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
    <connection from="n20_n30" to="n30_n31" fromLane="1" toLane="1" via=":n30_2_0" dir="l" state="m"/>
    <connection from="n20_n30" to="n30_n31" fromLane="2" toLane="2" via=":n30_2_1" dir="l" state="m"/>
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
    <connection from="n23_n33" to="n33_n32" fromLane="1" toLane="1" via=":n33_2_0" dir="r" state="m"/>
    <connection from="n23_n33" to="n33_n32" fromLane="2" toLane="2" via=":n33_2_1" dir="r" state="m"/>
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
    <connection from="n31_n30" to="n30_n20" fromLane="1" toLane="1" via=":n30_0_0" dir="r" state="M"/>
    <connection from="n31_n30" to="n30_n20" fromLane="2" toLane="2" via=":n30_0_1" dir="r" state="M"/>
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
    <connection from="n32_n33" to="n33_n23" fromLane="1" toLane="1" via=":n33_0_0" dir="l" state="M"/>
    <connection from="n32_n33" to="n33_n23" fromLane="2" toLane="2" via=":n33_0_1" dir="l" state="M"/>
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
    <connection from=":n00_0" to="n00_n10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n00_0" to="n00_n10" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":n00_2" to="n00_n01" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n00_2" to="n00_n01" fromLane="1" toLane="2" via=":n00_4_0" dir="r" state="m"/>
    <connection from=":n00_4" to="n00_n01" fromLane="0" toLane="2" dir="r" state="m"/>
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
    <connection from=":n03_0" to="n03_n02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n03_0" to="n03_n02" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":n03_2" to="n03_n13" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n03_2" to="n03_n13" fromLane="1" toLane="2" dir="r" state="M"/>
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
    <connection from=":n30_0" to="n30_n20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n30_0" to="n30_n20" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":n30_2" to="n30_n31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n30_2" to="n30_n31" fromLane="1" toLane="2" dir="l" state="M"/>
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
    <connection from=":n33_0" to="n33_n23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n33_0" to="n33_n23" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":n33_2" to="n33_n32" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n33_2" to="n33_n32" fromLane="1" toLane="2" via=":n33_4_0" dir="r" state="m"/>
    <connection from=":n33_4" to="n33_n32" fromLane="0" toLane="2" dir="r" state="m"/>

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
    <connection from=":n00_c0" to=":n00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n00_w0" to="n00_n10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n01_n00" to=":n00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n00_w1" to=":n00_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n00_w1" to="n00_n01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n10_n00" to=":n00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":n03_c0" to=":n03_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03_w0" to="n03_n02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n13_n03" to=":n03_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03_w1" to=":n03_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n03_w1" to="n03_n13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n02_n03" to=":n03_w1" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":n30_c0" to=":n30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_w0" to="n30_n20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n31_n30" to=":n30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_w1" to=":n30_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n30_w1" to="n30_n31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n20_n30" to=":n30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":n33_c0" to=":n33_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_w0" to="n33_n23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32_n33" to=":n33_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_w1" to=":n33_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n33_w1" to="n33_n32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n23_n33" to=":n33_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
