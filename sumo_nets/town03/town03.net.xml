<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-40.00,-60.00,460.00,458.74" origBoundary="-40.00,-60.00,460.00,458.74" projParameter="!"/>

    <edge id=":d1_0" function="internal">
        <lane id=":d1_0_0" index="0" disallow="pedestrian" speed="11.11" length="37.63" width="3.50" shape="453.48,429.36 451.27,439.21 446.52,446.52 439.21,451.27 429.36,453.48"/>
    </edge>
    <edge id=":d1_1" function="internal">
        <lane id=":d1_1_0" index="0" disallow="pedestrian" speed="8.88" length="7.46" width="3.50" shape="453.48,429.36 451.18,436.46"/>
    </edge>
    <edge id=":d1_6" function="internal">
        <lane id=":d1_6_0" index="0" disallow="pedestrian" speed="8.88" length="19.64" width="3.50" shape="451.18,436.46 446.44,440.28 440.36,440.42 434.01,436.49"/>
    </edge>
    <edge id=":d1_2" function="internal">
        <lane id=":d1_2_0" index="0" disallow="pedestrian" speed="8.03" length="21.83" width="3.50" shape="436.49,434.01 441.86,438.23 445.90,438.82 448.61,435.76 449.99,429.07"/>
    </edge>
    <edge id=":d1_3" function="internal">
        <lane id=":d1_3_0" index="0" disallow="pedestrian" speed="8.88" length="27.10" width="3.50" shape="436.49,434.01 440.42,440.36 440.28,446.44 436.46,451.18 429.36,453.48"/>
    </edge>
    <edge id=":d1_4" function="internal">
        <lane id=":d1_4_0" index="0" disallow="pedestrian" speed="8.03" length="17.81" width="3.50" shape="429.07,449.99 435.76,448.61 438.82,445.90 438.23,441.86 436.50,439.66"/>
    </edge>
    <edge id=":d1_5" function="internal">
        <lane id=":d1_5_0" index="0" disallow="pedestrian" speed="11.11" length="28.60" width="3.50" shape="429.07,449.99 437.62,448.08 443.95,443.95 448.08,437.62 449.11,433.01"/>
    </edge>
    <edge id=":d1_7" function="internal">
        <lane id=":d1_7_0" index="0" disallow="pedestrian" speed="8.03" length="4.03" width="3.50" shape="436.50,439.66 434.01,436.49"/>
    </edge>
    <edge id=":d1_8" function="internal">
        <lane id=":d1_8_0" index="0" disallow="pedestrian" speed="11.11" length="4.04" width="3.50" shape="449.11,433.01 449.99,429.07"/>
    </edge>
    <edge id=":d1_c0" function="crossing" crossingEdges="d1_x1 x1_d1">
        <lane id=":d1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="448.08,430.92 455.05,431.50" outlineShape="448.24,428.92 455.22,429.50 454.54,433.46 444.98,432.66 445.97,432.16 447.54,430.68"/>
    </edge>
    <edge id=":d1_c1" function="crossing" crossingEdges="d1_five five_d1">
        <lane id=":d1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="434.19,439.14 439.14,434.19" outlineShape="432.71,437.80 437.80,432.71 439.40,433.67 441.56,433.78 442.64,433.52 433.52,442.64 432.78,437.73 431.36,439.14 428.76,446.25 428.92,448.24 430.68,447.54 432.16,445.97 433.24,443.86 433.52,442.64"/>
    </edge>
    <edge id=":d1_c2" function="crossing" crossingEdges="d1_y1 y1_d1">
        <lane id=":d1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="431.50,455.05 430.92,448.08" outlineShape="429.50,455.22 428.92,448.24 430.68,447.54 432.16,445.97 432.66,444.98 433.46,454.54"/>
    </edge>
    <edge id=":d1_w0" function="walkingarea">
        <lane id=":d1_w0_0" index="0" allow="pedestrian" speed="2.78" length="24.40" width="4.00" shape="429.50,455.22 429.67,457.21 437.50,455.86 444.03,453.21 449.27,449.27 453.21,444.03 455.86,437.50 457.21,429.67 455.22,429.50 453.96,436.81 451.48,442.91 447.80,447.80 442.91,451.48 436.81,453.96"/>
    </edge>
    <edge id=":d1_w1" function="walkingarea">
        <lane id=":d1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.13" width="4.00" shape="448.24,428.92 446.25,428.76 439.14,431.36 437.73,432.78 439.40,433.67 441.56,433.78 443.86,433.24 445.97,432.16 447.54,430.68"/>
    </edge>
    <edge id=":d1_w2" function="walkingarea">
        <lane id=":d1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.13" width="4.00" shape="432.78,437.73 431.36,439.14 428.76,446.25 428.92,448.24 430.68,447.54 432.16,445.97 433.24,443.86 433.78,441.56 433.67,439.40"/>
    </edge>
    <edge id=":e1_0" function="internal">
        <lane id=":e1_0_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="324.75,218.00 323.95,212.42 321.56,208.44 317.58,206.05 316.00,205.82"/>
    </edge>
    <edge id=":e1_1" function="internal">
        <lane id=":e1_1_0" index="0" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="324.75,218.00 324.75,182.00"/>
        <lane id=":e1_1_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="328.25,218.00 328.25,182.00"/>
    </edge>
    <edge id=":e1_9" function="internal">
        <lane id=":e1_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="316.00,205.82 312.00,205.25"/>
    </edge>
    <edge id=":e1_3" function="internal">
        <lane id=":e1_3_0" index="0" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="335.25,182.00 335.25,218.00"/>
        <lane id=":e1_3_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="331.75,182.00 331.75,218.00"/>
    </edge>
    <edge id=":e1_5" function="internal">
        <lane id=":e1_5_0" index="0" disallow="pedestrian" speed="11.77" length="6.07" width="3.50" shape="331.75,182.00 330.89,188.01"/>
    </edge>
    <edge id=":e1_10" function="internal">
        <lane id=":e1_10_0" index="0" disallow="pedestrian" speed="11.77" length="25.78" width="3.50" shape="330.89,188.01 330.52,190.64 326.81,196.81 320.64,200.52 312.00,201.75"/>
    </edge>
    <edge id=":e1_6" function="internal">
        <lane id=":e1_6_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="312.00,194.75 317.58,193.95 321.56,191.56 323.95,187.58 324.18,186.00"/>
        <lane id=":e1_6_1" index="1" disallow="pedestrian" speed="10.72" length="22.17" width="3.50" shape="312.00,198.25 319.11,197.23 324.19,194.19 327.23,189.11 327.68,186.00"/>
    </edge>
    <edge id=":e1_8" function="internal">
        <lane id=":e1_8_0" index="0" disallow="pedestrian" speed="11.77" length="27.81" width="3.50" shape="312.00,198.25 320.64,199.48 326.81,203.19 330.52,209.36 331.18,214.00"/>
    </edge>
    <edge id=":e1_11" function="internal">
        <lane id=":e1_11_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="324.18,186.00 324.75,182.00"/>
        <lane id=":e1_11_1" index="1" disallow="pedestrian" speed="10.72" length="4.04" width="3.50" shape="327.68,186.00 328.25,182.00"/>
    </edge>
    <edge id=":e1_12" function="internal">
        <lane id=":e1_12_0" index="0" disallow="pedestrian" speed="11.77" length="4.04" width="3.50" shape="331.18,214.00 331.75,218.00"/>
    </edge>
    <edge id=":e1_c0" function="crossing" crossingEdges="e1_five five_e1">
        <lane id=":e1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="337.00,216.00 323.00,216.00" outlineShape="337.00,218.00 323.00,218.00 322.69,214.64 322.48,214.00 337.00,214.00"/>
    </edge>
    <edge id=":e1_c1" function="crossing" crossingEdges="e1_se se_e1">
        <lane id=":e1_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="323.00,184.00 337.00,184.00" outlineShape="323.00,182.00 337.00,182.00 337.00,186.00 322.48,186.00 322.69,185.36"/>
    </edge>
    <edge id=":e1_c2" function="crossing" crossingEdges="e1_rE rE_e1">
        <lane id=":e1_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="314.00,207.00 314.00,193.00" outlineShape="312.00,207.10 312.00,192.90 315.36,192.69 316.00,192.48 316.00,207.52 315.36,207.31"/>
    </edge>
    <edge id=":e1_w0" function="walkingarea">
        <lane id=":e1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="312.00,207.00 312.00,209.00 321.00,218.00 323.00,218.00 322.69,214.64 321.78,211.89 320.25,209.75 318.11,208.22 315.36,207.31"/>
    </edge>
    <edge id=":e1_w1" function="walkingarea">
        <lane id=":e1_w1_0" index="0" allow="pedestrian" speed="2.78" length="23.42" width="4.00" shape="337.00,214.00 337.00,218.00 339.00,218.00 339.00,182.00 337.00,182.00 337.00,186.00"/>
    </edge>
    <edge id=":e1_w2" function="walkingarea">
        <lane id=":e1_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="323.00,182.00 321.00,182.00 312.00,191.00 312.00,193.00 315.36,192.69 318.11,191.78 320.25,190.25 321.78,188.11 322.69,185.36"/>
    </edge>
    <edge id=":five_0" function="internal">
        <lane id=":five_0_0" index="0" disallow="pedestrian" speed="10.84" length="22.79" width="3.50" shape="328.25,352.28 327.23,344.83 324.19,339.51 319.11,336.31 316.00,335.85"/>
    </edge>
    <edge id=":five_1" function="internal">
        <lane id=":five_1_0" index="0" disallow="pedestrian" speed="12.50" length="40.35" width="3.50" shape="328.25,352.28 324.75,312.00"/>
        <lane id=":five_1_1" index="1" disallow="pedestrian" speed="12.50" length="40.35" width="3.50" shape="328.25,352.28 328.25,312.00"/>
    </edge>
    <edge id=":five_3" function="internal">
        <lane id=":five_3_0" index="0" disallow="pedestrian" speed="11.11" length="11.04" width="3.50" shape="328.25,352.28 329.75,341.77 329.97,341.41"/>
    </edge>
    <edge id=":five_4" function="internal">
        <lane id=":five_4_0" index="0" disallow="pedestrian" speed="8.67" length="5.23" width="3.50" shape="328.25,352.28 329.54,347.21"/>
    </edge>
    <edge id=":five_22" function="internal">
        <lane id=":five_22_0" index="0" disallow="pedestrian" speed="10.84" length="4.04" width="3.50" shape="316.00,335.85 312.00,335.25"/>
    </edge>
    <edge id=":five_23" function="internal">
        <lane id=":five_23_0" index="0" disallow="pedestrian" speed="11.11" length="27.72" width="3.50" shape="329.97,341.41 334.26,334.26 341.77,329.75 352.28,328.25"/>
    </edge>
    <edge id=":five_24" function="internal">
        <lane id=":five_24_0" index="0" disallow="pedestrian" speed="8.67" length="21.56" width="3.50" shape="329.54,347.21 330.06,345.19 334.63,341.18 340.70,340.78 346.99,344.52"/>
    </edge>
    <edge id=":five_5" function="internal">
        <lane id=":five_5_0" index="0" disallow="pedestrian" speed="7.97" length="18.33" width="3.50" shape="344.52,346.99 338.93,342.53 334.94,341.93 332.55,345.18 332.20,348.28"/>
    </edge>
    <edge id=":five_6" function="internal">
        <lane id=":five_6_0" index="0" disallow="pedestrian" speed="12.50" length="31.45" width="3.50" shape="344.52,346.99 338.08,341.85 330.52,338.19 321.82,335.98 316.00,335.55"/>
    </edge>
    <edge id=":five_7" function="internal">
        <lane id=":five_7_0" index="0" disallow="pedestrian" speed="12.50" length="35.56" width="3.50" shape="344.52,346.99 337.40,338.70 332.32,330.11 329.27,321.21 328.69,316.00"/>
    </edge>
    <edge id=":five_8" function="internal">
        <lane id=":five_8_0" index="0" disallow="pedestrian" speed="8.67" length="22.66" width="3.50" shape="344.52,346.99 340.78,340.70 341.18,334.63 345.19,330.06 348.28,329.27"/>
    </edge>
    <edge id=":five_25" function="internal">
        <lane id=":five_25_0" index="0" disallow="pedestrian" speed="7.97" length="4.03" width="3.50" shape="332.20,348.28 331.75,352.28"/>
    </edge>
    <edge id=":five_26" function="internal">
        <lane id=":five_26_0" index="0" disallow="pedestrian" speed="12.50" length="4.01" width="3.50" shape="316.00,335.55 312.00,335.25"/>
    </edge>
    <edge id=":five_27" function="internal">
        <lane id=":five_27_0" index="0" disallow="pedestrian" speed="12.50" length="4.02" width="3.50" shape="328.69,316.00 328.25,312.00"/>
    </edge>
    <edge id=":five_28" function="internal">
        <lane id=":five_28_0" index="0" disallow="pedestrian" speed="8.67" length="4.13" width="3.50" shape="348.28,329.27 352.28,328.25"/>
    </edge>
    <edge id=":five_9" function="internal">
        <lane id=":five_9_0" index="0" disallow="pedestrian" speed="7.97" length="18.33" width="3.50" shape="352.28,331.75 345.18,332.55 341.93,334.94 342.53,338.93 344.48,341.37"/>
    </edge>
    <edge id=":five_10" function="internal">
        <lane id=":five_10_0" index="0" disallow="pedestrian" speed="11.11" length="29.07" width="3.50" shape="352.28,331.75 343.30,333.03 336.88,336.88 333.03,343.30 332.32,348.28"/>
    </edge>
    <edge id=":five_11" function="internal">
        <lane id=":five_11_0" index="0" disallow="pedestrian" speed="12.50" length="40.35" width="3.50" shape="352.28,331.75 312.00,335.25"/>
        <lane id=":five_11_1" index="1" disallow="pedestrian" speed="12.50" length="40.35" width="3.50" shape="352.28,331.75 312.00,331.75"/>
    </edge>
    <edge id=":five_13" function="internal">
        <lane id=":five_13_0" index="0" disallow="pedestrian" speed="12.39" length="11.87" width="3.50" shape="352.28,331.75 341.77,330.52 340.61,329.95"/>
    </edge>
    <edge id=":five_29" function="internal">
        <lane id=":five_29_0" index="0" disallow="pedestrian" speed="7.97" length="4.03" width="3.50" shape="344.48,341.37 346.99,344.52"/>
    </edge>
    <edge id=":five_30" function="internal">
        <lane id=":five_30_0" index="0" disallow="pedestrian" speed="11.11" length="4.04" width="3.50" shape="332.32,348.28 331.75,352.28"/>
    </edge>
    <edge id=":five_31" function="internal">
        <lane id=":five_31_0" index="0" disallow="pedestrian" speed="12.39" length="23.50" width="3.50" shape="340.61,329.95 334.26,326.81 329.75,320.64 328.25,312.00"/>
    </edge>
    <edge id=":five_14" function="internal">
        <lane id=":five_14_0" index="0" disallow="pedestrian" speed="10.84" length="22.80" width="3.50" shape="335.25,312.00 336.31,319.11 339.51,324.19 344.83,327.23 348.28,327.70"/>
    </edge>
    <edge id=":five_15" function="internal">
        <lane id=":five_15_0" index="0" disallow="pedestrian" speed="12.50" length="31.43" width="3.50" shape="335.25,312.00 335.98,321.82 338.19,330.52 341.85,338.08 344.48,341.37"/>
    </edge>
    <edge id=":five_16" function="internal">
        <lane id=":five_16_0" index="0" disallow="pedestrian" speed="12.50" length="40.43" width="3.50" shape="335.25,312.00 331.75,352.28"/>
    </edge>
    <edge id=":five_17" function="internal">
        <lane id=":five_17_0" index="0" disallow="pedestrian" speed="11.77" length="6.07" width="3.50" shape="331.75,312.00 330.89,318.01"/>
    </edge>
    <edge id=":five_32" function="internal">
        <lane id=":five_32_0" index="0" disallow="pedestrian" speed="10.84" length="4.04" width="3.50" shape="348.28,327.70 352.28,328.25"/>
    </edge>
    <edge id=":five_33" function="internal">
        <lane id=":five_33_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" width="3.50" shape="344.48,341.37 346.99,344.52"/>
    </edge>
    <edge id=":five_34" function="internal">
        <lane id=":five_34_0" index="0" disallow="pedestrian" speed="11.77" length="25.78" width="3.50" shape="330.89,318.01 330.52,320.64 326.81,326.81 320.64,330.52 312.00,331.75"/>
    </edge>
    <edge id=":five_18" function="internal">
        <lane id=":five_18_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="312.00,324.75 317.58,323.95 321.56,321.56 323.95,317.58 324.18,316.00"/>
    </edge>
    <edge id=":five_19" function="internal">
        <lane id=":five_19_0" index="0" disallow="pedestrian" speed="12.50" length="40.43" width="3.50" shape="312.00,324.75 352.28,328.25"/>
    </edge>
    <edge id=":five_20" function="internal">
        <lane id=":five_20_0" index="0" disallow="pedestrian" speed="12.50" length="7.80" width="3.50" shape="312.00,328.25 319.75,329.11"/>
    </edge>
    <edge id=":five_21" function="internal">
        <lane id=":five_21_0" index="0" disallow="pedestrian" speed="12.39" length="5.04" width="3.50" shape="312.00,328.25 316.97,329.11"/>
    </edge>
    <edge id=":five_35" function="internal">
        <lane id=":five_35_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="324.18,316.00 324.75,312.00"/>
    </edge>
    <edge id=":five_36" function="internal">
        <lane id=":five_36_0" index="0" disallow="pedestrian" speed="12.50" length="31.79" width="3.50" shape="319.75,329.11 321.21,329.27 330.11,332.32 338.70,337.40 346.99,344.52"/>
    </edge>
    <edge id=":five_37" function="internal">
        <lane id=":five_37_0" index="0" disallow="pedestrian" speed="12.39" length="30.33" width="3.50" shape="316.97,329.11 320.64,329.75 326.81,334.26 330.52,341.77 331.75,352.28"/>
    </edge>
    <edge id=":five_c0" function="crossing" crossingEdges="five_y1 y1_five">
        <lane id=":five_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="333.50,350.28 326.50,350.28" outlineShape="333.50,352.28 326.50,352.28 326.15,348.28 336.95,348.28 335.48,349.11 334.05,350.58"/>
    </edge>
    <edge id=":five_c1" function="crossing" crossingEdges="five_d1 d1_five">
        <lane id=":five_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="346.81,341.86 341.86,346.81" outlineShape="348.30,343.21 343.21,348.30 341.69,347.42 339.63,347.39 338.01,347.84 347.84,338.01 347.39,339.63 347.42,341.69"/>
    </edge>
    <edge id=":five_c2" function="crossing" crossingEdges="five_x1 x1_five">
        <lane id=":five_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="350.28,326.50 350.28,333.50" outlineShape="352.28,326.50 352.28,333.50 350.58,334.05 349.11,335.48 348.28,336.95 348.28,326.15"/>
    </edge>
    <edge id=":five_c3" function="crossing" crossingEdges="five_e1 e1_five">
        <lane id=":five_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="323.00,314.00 337.00,314.00" outlineShape="323.00,312.00 337.00,312.00 337.38,316.00 322.48,316.00 322.69,315.36"/>
    </edge>
    <edge id=":five_c4" function="crossing" crossingEdges="five_n1 n1_five">
        <lane id=":five_c4_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="314.00,337.00 314.00,323.00" outlineShape="312.00,337.00 312.00,323.00 315.36,322.69 316.00,322.48 316.00,337.38"/>
    </edge>
    <edge id=":five_w0" function="walkingarea">
        <lane id=":five_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.41" width="4.00" shape="312.00,337.00 312.00,339.00 324.50,352.28 326.50,352.28 326.10,347.61 324.89,343.79 322.88,340.82 320.06,338.70 316.43,337.42"/>
    </edge>
    <edge id=":five_w1" function="walkingarea">
        <lane id=":five_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="333.50,352.28 335.50,352.28 341.86,349.64 343.28,348.23 341.69,347.42 339.63,347.39 337.45,347.99 335.48,349.11 334.05,350.58"/>
    </edge>
    <edge id=":five_w2" function="walkingarea">
        <lane id=":five_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="348.23,343.28 349.64,341.86 352.28,335.50 352.28,333.50 350.58,334.05 349.11,335.48 347.99,337.45 347.39,339.63 347.42,341.69"/>
    </edge>
    <edge id=":five_w3" function="walkingarea">
        <lane id=":five_w3_0" index="0" allow="pedestrian" speed="2.78" length="13.41" width="4.00" shape="352.28,326.50 352.28,324.50 339.00,312.00 337.00,312.00 337.42,316.43 338.70,320.06 340.82,322.88 343.79,324.89 347.61,326.10"/>
    </edge>
    <edge id=":five_w4" function="walkingarea">
        <lane id=":five_w4_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="323.00,312.00 321.00,312.00 312.00,321.00 312.00,323.00 315.36,322.69 318.11,321.78 320.25,320.25 321.78,318.11 322.69,315.36"/>
    </edge>
    <edge id=":m1_0" function="internal">
        <lane id=":m1_0_0" index="0" disallow="pedestrian" speed="13.89" length="29.09" width="3.50" shape="143.42,205.25 114.33,205.25"/>
        <lane id=":m1_0_1" index="1" disallow="pedestrian" speed="13.89" length="29.09" width="3.50" shape="143.42,201.75 114.33,201.75"/>
    </edge>
    <edge id=":m1_2" function="internal">
        <lane id=":m1_2_0" index="0" disallow="pedestrian" speed="11.91" length="4.69" width="3.50" shape="143.42,201.75 138.81,200.88"/>
    </edge>
    <edge id=":m1_8" function="internal">
        <lane id=":m1_8_0" index="0" disallow="pedestrian" speed="11.91" length="24.81" width="3.50" shape="138.81,200.88 136.71,200.49 131.57,196.71 127.97,190.42 125.94,181.60"/>
    </edge>
    <edge id=":m1_3" function="internal">
        <lane id=":m1_3_0" index="0" disallow="pedestrian" speed="10.27" length="21.68" width="3.50" shape="129.41,181.17 130.92,187.11 133.76,191.36 137.93,193.90 143.42,194.75"/>
    </edge>
    <edge id=":m1_4" function="internal">
        <lane id=":m1_4_0" index="0" disallow="pedestrian" speed="11.08" length="30.74" width="3.50" shape="129.41,181.17 129.79,190.32 127.85,196.73 122.91,200.51 114.33,201.75"/>
    </edge>
    <edge id=":m1_5" function="internal">
        <lane id=":m1_5_0" index="0" disallow="pedestrian" speed="9.16" length="16.58" width="3.50" shape="114.33,194.75 120.03,193.93 123.86,191.46 125.83,187.36 125.86,185.65"/>
    </edge>
    <edge id=":m1_6" function="internal">
        <lane id=":m1_6_0" index="0" disallow="pedestrian" speed="13.89" length="29.09" width="3.50" shape="114.33,194.75 143.42,194.75"/>
        <lane id=":m1_6_1" index="1" disallow="pedestrian" speed="13.89" length="29.09" width="3.50" shape="114.33,198.25 143.42,198.25"/>
    </edge>
    <edge id=":m1_9" function="internal">
        <lane id=":m1_9_0" index="0" disallow="pedestrian" speed="9.16" length="4.04" width="3.50" shape="125.86,185.65 125.94,181.60"/>
    </edge>
    <edge id=":m1_c0" function="crossing" crossingEdges="m1_rW rW_m1">
        <lane id=":m1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="141.42,193.00 141.42,207.00" outlineShape="143.42,192.90 143.42,207.10 139.42,207.00 139.42,192.43 140.09,192.67"/>
    </edge>
    <edge id=":m1_c1" function="crossing" crossingEdges="m1_t0 t0_m1">
        <lane id=":m1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="124.45,183.81 131.39,182.94" outlineShape="124.20,181.82 131.15,180.95 131.25,180.94 131.91,184.63 132.01,184.88 124.18,185.85 124.31,185.24"/>
    </edge>
    <edge id=":m1_c2" function="crossing" crossingEdges="m1_w1 w1_m1">
        <lane id=":m1_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="116.33,207.00 116.33,193.00" outlineShape="114.33,207.10 114.33,192.90 117.74,192.69 118.33,192.48 118.33,207.00"/>
    </edge>
    <edge id=":m1_w0" function="walkingarea">
        <lane id=":m1_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.81" width="4.00" shape="118.33,207.00 114.33,207.00 114.33,209.00 143.42,209.00 143.42,207.00 139.42,207.00"/>
    </edge>
    <edge id=":m1_w1" function="walkingarea">
        <lane id=":m1_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.82" width="4.00" shape="143.42,193.00 143.42,191.00 133.13,180.71 131.15,180.95 131.91,184.63 133.18,187.65 134.97,189.99 137.27,191.66 140.09,192.67"/>
    </edge>
    <edge id=":m1_w2" function="walkingarea">
        <lane id=":m1_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.36" width="4.00" shape="124.20,181.82 122.22,182.07 114.33,191.00 114.33,193.00 117.74,192.69 120.44,191.76 122.43,190.21 123.73,188.03 124.31,185.24"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="218.00,335.25 182.00,335.25"/>
        <lane id=":n1_0_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="218.00,331.75 182.00,331.75"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" disallow="pedestrian" speed="11.77" length="31.85" width="3.50" shape="218.00,331.75 209.36,330.52 203.19,326.81 199.48,320.64 198.25,312.00"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="205.25,312.00 206.05,317.58 208.44,321.56 212.42,323.95 214.00,324.18"/>
        <lane id=":n1_3_1" index="1" disallow="pedestrian" speed="10.72" length="22.17" width="3.50" shape="201.75,312.00 202.77,319.11 205.81,324.19 210.89,327.23 214.00,327.68"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" disallow="pedestrian" speed="11.77" length="31.85" width="3.50" shape="201.75,312.00 200.52,320.64 196.81,326.81 190.64,330.52 182.00,331.75"/>
    </edge>
    <edge id=":n1_10" function="internal">
        <lane id=":n1_10_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="214.00,324.18 218.00,324.75"/>
        <lane id=":n1_10_1" index="1" disallow="pedestrian" speed="10.72" length="4.04" width="3.50" shape="214.00,327.68 218.00,328.25"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" disallow="pedestrian" speed="9.55" length="20.56" width="3.50" shape="182.00,324.75 187.58,323.95 191.56,321.56 193.95,317.58 194.75,312.00"/>
        <lane id=":n1_6_1" index="1" disallow="pedestrian" speed="10.72" length="26.21" width="3.50" shape="182.00,328.25 189.11,327.23 194.19,324.19 197.23,319.11 198.25,312.00"/>
    </edge>
    <edge id=":n1_8" function="internal">
        <lane id=":n1_8_0" index="0" disallow="pedestrian" speed="13.89" length="36.10" width="3.50" shape="182.00,328.25 191.84,327.70 200.00,326.50 208.16,325.30 218.00,324.75"/>
        <lane id=":n1_8_1" index="1" disallow="pedestrian" speed="13.89" length="36.10" width="3.50" shape="182.00,328.25 218.00,328.25"/>
    </edge>
    <edge id=":n1_c0" function="crossing" crossingEdges="n1_five five_n1">
        <lane id=":n1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="216.00,323.00 216.00,337.00" outlineShape="218.00,323.00 218.00,337.00 214.00,337.00 214.00,322.48 214.64,322.69"/>
    </edge>
    <edge id=":n1_c1" function="crossing" crossingEdges="n1_rN rN_n1">
        <lane id=":n1_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="193.00,314.00 207.00,314.00" outlineShape="192.90,312.00 207.10,312.00 207.31,315.36 207.52,316.00 192.48,316.00 192.69,315.36"/>
    </edge>
    <edge id=":n1_c2" function="crossing" crossingEdges="n1_nw nw_n1">
        <lane id=":n1_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="184.00,337.00 184.00,323.00" outlineShape="182.00,337.00 182.00,323.00 185.36,322.69 186.00,322.48 186.00,337.00"/>
    </edge>
    <edge id=":n1_w0" function="walkingarea">
        <lane id=":n1_w0_0" index="0" allow="pedestrian" speed="2.78" length="23.42" width="4.00" shape="186.00,337.00 182.00,337.00 182.00,339.00 218.00,339.00 218.00,337.00 214.00,337.00"/>
    </edge>
    <edge id=":n1_w1" function="walkingarea">
        <lane id=":n1_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="218.00,323.00 218.00,321.00 209.00,312.00 207.00,312.00 207.31,315.36 208.22,318.11 209.75,320.25 211.89,321.78 214.64,322.69"/>
    </edge>
    <edge id=":n1_w2" function="walkingarea">
        <lane id=":n1_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="193.00,312.00 191.00,312.00 182.00,321.00 182.00,323.00 185.36,322.69 188.11,321.78 190.25,320.25 191.78,318.11 192.69,315.36"/>
    </edge>
    <edge id=":nw.n1_0" function="internal">
        <lane id=":nw.n1_0_0" index="0" disallow="pedestrian" speed="10.04" length="1.23" width="3.50" shape="84.44,335.25 84.03,335.25 83.74,335.24 83.46,335.22 83.04,335.18"/>
        <lane id=":nw.n1_0_1" index="1" disallow="pedestrian" speed="10.04" length="1.23" width="3.50" shape="84.44,331.75 84.13,331.75 83.91,331.74 83.70,331.73 83.39,331.70"/>
    </edge>
    <edge id=":nw.n1_2" function="internal">
        <lane id=":nw.n1_2_0" index="0" disallow="pedestrian" speed="10.04" length="0.54" width="3.50" shape="84.07,324.73 84.18,324.74 84.26,324.75 84.33,324.75 84.44,324.75"/>
        <lane id=":nw.n1_2_1" index="1" disallow="pedestrian" speed="10.04" length="0.54" width="3.50" shape="83.73,328.21 83.94,328.24 84.09,328.25 84.23,328.25 84.44,328.25"/>
    </edge>
    <edge id=":nw.n1_c0" function="crossing" crossingEdges="nw_n1 n1_nw">
        <lane id=":nw.n1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="82.44,323.00 82.44,337.00" outlineShape="84.44,323.00 84.44,337.00 82.67,338.91 83.05,338.95 83.33,338.97 83.56,338.99 83.79,339.00 84.07,339.00 84.44,339.00 84.44,337.05 80.44,337.00 80.44,323.00 84.41,321.39 84.25,322.99"/>
    </edge>
    <edge id=":nw.n1_w0" function="walkingarea">
        <lane id=":nw.n1_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.63" width="4.00" shape="82.87,336.92 82.67,338.91 83.05,338.95 83.33,338.97 83.56,338.99 83.79,339.00 84.07,339.00 84.44,339.00 84.44,337.00 84.11,337.00 83.86,337.00 83.66,336.99 83.45,336.98 83.20,336.96"/>
    </edge>
    <edge id=":nw.n1_w1" function="walkingarea">
        <lane id=":nw.n1_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="84.44,323.00 84.44,321.00 84.25,322.99 84.29,322.99 84.32,323.00 84.35,323.00 84.37,323.00 84.40,323.00"/>
    </edge>
    <edge id=":nw.w1_0" function="internal">
        <lane id=":nw.w1_0_0" index="0" disallow="pedestrian" speed="10.04" length="1.23" width="3.50" shape="64.82,316.96 64.78,316.54 64.76,316.26 64.75,315.97 64.75,315.56"/>
        <lane id=":nw.w1_0_1" index="1" disallow="pedestrian" speed="10.04" length="1.23" width="3.50" shape="68.30,316.61 68.27,316.30 68.26,316.09 68.25,315.87 68.25,315.56"/>
    </edge>
    <edge id=":nw.w1_2" function="internal">
        <lane id=":nw.w1_2_0" index="0" disallow="pedestrian" speed="10.04" length="0.54" width="3.50" shape="75.25,315.56 75.25,315.67 75.25,315.74 75.26,315.82 75.27,315.93"/>
        <lane id=":nw.w1_2_1" index="1" disallow="pedestrian" speed="10.04" length="0.54" width="3.50" shape="71.75,315.56 71.75,315.77 71.75,315.91 71.76,316.06 71.79,316.27"/>
    </edge>
    <edge id=":nw.w1_c0" function="crossing" crossingEdges="nw.w1.n1 nw.n1.w1">
        <lane id=":nw.w1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="76.81,313.76 62.88,315.14" outlineShape="77.01,315.75 63.08,317.13 61.00,315.56 61.00,315.93 61.00,316.21 61.01,316.44 61.03,316.67 61.05,316.95 61.09,317.33 62.98,317.14 62.68,313.15 76.62,311.77 78.61,315.56 77.00,315.56"/>
    </edge>
    <edge id=":nw.w1_w0" function="walkingarea">
        <lane id=":nw.w1_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.63" width="4.00" shape="63.00,315.56 61.00,315.56 61.00,315.93 61.00,316.21 61.01,316.44 61.03,316.67 61.05,316.95 61.09,317.33 63.08,317.13 63.04,316.80 63.02,316.55 63.01,316.34 63.00,316.14 63.00,315.89"/>
    </edge>
    <edge id=":nw.w1_w1" function="walkingarea">
        <lane id=":nw.w1_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="77.01,315.75 79.00,315.56 77.00,315.56 77.00,315.60 77.00,315.63 77.00,315.65 77.00,315.68 77.01,315.71"/>
    </edge>
    <edge id=":q1.q3_0" function="internal">
        <lane id=":q1.q3_0_0" index="0" disallow="pedestrian" speed="9.35" length="17.40" width="3.50" shape="461.75,47.16 461.96,52.34 462.12,55.98 461.52,59.44 459.47,64.06"/>
    </edge>
    <edge id=":q1.q3_1" function="internal">
        <lane id=":q1.q3_1_0" index="0" disallow="pedestrian" speed="8.65" length="16.65" width="3.50" shape="452.24,62.08 455.33,58.26 457.16,55.30 458.03,52.01 458.25,47.16"/>
    </edge>
    <edge id=":q1.q3_c0" function="crossing" crossingEdges="q1_q3 q3_q1">
        <lane id=":q1.q3_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="456.50,49.16 463.50,49.16" outlineShape="456.50,47.16 463.50,47.16 463.61,51.03 463.62,51.16 456.31,51.16 456.41,50.37"/>
    </edge>
    <edge id=":q1.q3_w0" function="walkingarea">
        <lane id=":q1.q3_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.83" width="4.00" shape="461.37,64.22 463.13,65.16 464.79,61.68 465.65,58.95 465.92,56.56 465.84,54.08 465.62,51.09 465.50,47.16 463.50,47.16 463.61,51.03 463.79,53.97 463.84,56.41 463.53,58.77 462.66,61.45"/>
    </edge>
    <edge id=":q1.q3_w1" function="walkingarea">
        <lane id=":q1.q3_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.36" width="4.00" shape="456.50,47.16 454.50,47.16 450.01,59.74 451.93,60.33 452.95,58.46 454.45,56.48 455.47,54.70 456.10,52.77 456.41,50.37"/>
    </edge>
    <edge id=":q1.se_0" function="internal">
        <lane id=":q1.se_0_0" index="0" disallow="pedestrian" speed="10.74" length="17.80" width="3.50" shape="454.06,69.47 449.35,72.15 446.00,73.94 442.46,74.94 437.16,75.25"/>
        <lane id=":q1.se_0_1" index="1" disallow="pedestrian" speed="10.74" length="17.80" width="3.50" shape="454.06,69.47 449.44,71.52 445.98,72.12 442.34,71.96 437.16,71.75"/>
    </edge>
    <edge id=":q1.se_2" function="internal">
        <lane id=":q1.se_2_0" index="0" disallow="pedestrian" speed="10.04" length="16.15" width="3.50" shape="437.16,64.75 442.93,64.59 447.34,64.12 450.41,63.34 452.12,62.23"/>
        <lane id=":q1.se_2_1" index="1" disallow="pedestrian" speed="10.04" length="16.15" width="3.50" shape="437.16,68.25 442.21,68.60 445.88,68.97 449.21,68.38 453.23,65.83"/>
    </edge>
    <edge id=":q1.se_c0" function="crossing" crossingEdges="q1.se.q3 q1.q3.se">
        <lane id=":q1.se_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.97" width="4.00" shape="449.49,62.67 453.12,71.96" outlineShape="451.32,61.85 455.02,71.33 451.37,72.98 447.25,62.41 451.36,61.94 451.87,60.52 449.96,59.94 437.16,61.00 437.16,63.00 440.89,62.95 444.03,62.79 446.59,62.53 447.25,62.41"/>
    </edge>
    <edge id=":q1.se_w0" function="walkingarea">
        <lane id=":q1.se_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.37" width="4.00" shape="437.16,77.00 437.16,79.00 441.20,78.87 444.18,78.47 446.58,77.74 448.89,76.64 451.59,75.12 455.16,73.13 454.22,71.37 454.98,71.23 451.35,72.99 448.70,74.52 446.43,75.66 444.08,76.43 441.14,76.86"/>
    </edge>
    <edge id=":q1.se_w1" function="walkingarea">
        <lane id=":q1.se_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.68" width="4.00" shape="451.36,61.94 451.87,60.52 449.96,59.94 437.16,61.00 437.16,63.00 440.89,62.95 444.03,62.79 446.59,62.53 448.57,62.17 449.96,61.70"/>
    </edge>
    <edge id=":q2.q3_0" function="internal">
        <lane id=":q2.q3_0_0" index="0" disallow="pedestrian" speed="9.35" length="17.22" width="3.50" shape="352.67,-58.25 347.52,-58.55 343.79,-58.83 340.42,-58.12 336.33,-55.46"/>
    </edge>
    <edge id=":q2.q3_1" function="internal">
        <lane id=":q2.q3_1_0" index="0" disallow="pedestrian" speed="8.65" length="18.06" width="3.50" shape="335.22,-63.06 339.97,-64.59 343.56,-63.95 347.34,-62.53 352.67,-61.75"/>
    </edge>
    <edge id=":q2.q3_c0" function="crossing" crossingEdges="q2_q3 q3_q2">
        <lane id=":q2.q3_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="350.67,-63.50 350.67,-56.50" outlineShape="352.67,-63.50 352.67,-56.50 349.28,-56.66 348.67,-56.73 348.67,-63.89"/>
    </edge>
    <edge id=":q2.q3_w0" function="walkingarea">
        <lane id=":q2.q3_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.56" width="4.00" shape="336.55,-53.37 338.10,-52.11 352.67,-54.50 352.67,-56.50 349.28,-56.66 346.62,-56.97 344.40,-57.14 342.32,-56.90 340.10,-55.99"/>
    </edge>
    <edge id=":q2.q3_w1" function="walkingarea">
        <lane id=":q2.q3_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.08" width="4.00" shape="352.67,-63.50 352.67,-65.50 348.68,-65.90 345.63,-66.81 343.09,-67.79 340.64,-68.41 337.86,-68.23 334.33,-66.83 335.27,-65.06 337.92,-66.01 340.69,-66.23 343.13,-65.66 345.66,-64.74 348.70,-63.88"/>
    </edge>
    <edge id=":q2.se_0" function="internal">
        <lane id=":q2.se_0_0" index="0" disallow="pedestrian" speed="10.04" length="17.68" width="3.50" shape="324.75,-37.33 324.51,-42.67 324.30,-46.44 324.86,-50.02 326.94,-54.78"/>
        <lane id=":q2.se_0_1" index="1" disallow="pedestrian" speed="10.04" length="17.68" width="3.50" shape="328.25,-37.33 328.06,-42.52 327.93,-46.16 328.56,-49.62 330.62,-54.24"/>
    </edge>
    <edge id=":q2.se_2" function="internal">
        <lane id=":q2.se_2_0" index="0" disallow="pedestrian" speed="10.74" length="17.22" width="3.50" shape="334.54,-53.67 332.46,-49.60 332.95,-46.20 334.41,-42.44 335.25,-37.33"/>
        <lane id=":q2.se_2_1" index="1" disallow="pedestrian" speed="10.74" length="17.22" width="3.50" shape="334.54,-53.67 331.88,-49.58 331.17,-46.21 331.45,-42.48 331.75,-37.33"/>
    </edge>
    <edge id=":q2.se_c0" function="crossing" crossingEdges="q2_se se_q2">
        <lane id=":q2.se_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="337.00,-39.33 323.00,-39.33" outlineShape="337.00,-37.33 323.00,-37.33 322.88,-41.32 336.36,-41.33 336.58,-40.70"/>
    </edge>
    <edge id=":q2.se_w0" function="walkingarea">
        <lane id=":q2.se_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.05" width="4.00" shape="324.94,-54.73 323.17,-55.67 321.50,-52.13 320.68,-49.35 320.46,-46.91 320.60,-44.38 320.86,-41.33 321.00,-37.33 323.00,-37.33 322.88,-41.32 322.66,-44.36 322.57,-46.87 322.85,-49.30 323.72,-52.07"/>
    </edge>
    <edge id=":q2.se_w1" function="walkingarea">
        <lane id=":q2.se_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.26" width="4.00" shape="337.00,-37.33 339.00,-37.33 337.97,-51.95 336.43,-53.22 334.29,-49.91 334.02,-47.69 334.63,-45.60 335.64,-43.36 336.58,-40.70"/>
    </edge>
    <edge id=":q3.q1_0" function="internal">
        <lane id=":q3.q1_0_0" index="0" disallow="pedestrian" speed="9.35" length="0.37" width="3.50" shape="458.25,-45.73 458.25,-45.84 458.25,-45.91 458.24,-45.99 458.23,-46.10"/>
    </edge>
    <edge id=":q3.q1_1" function="internal">
        <lane id=":q3.q1_1_0" index="0" disallow="pedestrian" speed="9.35" length="0.71" width="3.50" shape="461.71,-46.44 461.74,-46.23 461.75,-46.09 461.75,-45.94 461.75,-45.73"/>
    </edge>
    <edge id=":q3.q1_c0" function="crossing" crossingEdges="q3_q1 q1_q3">
        <lane id=":q3.q1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="463.50,-47.73 456.50,-47.73" outlineShape="463.50,-45.73 456.50,-45.73 454.89,-45.77 454.50,-45.73 456.45,-45.73 456.50,-49.73 463.50,-49.73 465.45,-46.81 463.46,-46.61 463.47,-46.43 463.49,-46.29 463.49,-46.17 463.50,-46.06 463.50,-45.92"/>
    </edge>
    <edge id=":q3.q1_w0" function="walkingarea">
        <lane id=":q3.q1_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="456.49,-45.93 454.50,-45.73 456.50,-45.73 456.50,-45.77 456.50,-45.80 456.50,-45.83 456.50,-45.85 456.49,-45.88"/>
    </edge>
    <edge id=":q3.q1_w1" function="walkingarea">
        <lane id=":q3.q1_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="463.50,-45.73 465.50,-45.73 465.50,-45.96 465.50,-46.13 465.49,-46.27 465.48,-46.41 465.47,-46.58 465.45,-46.81 463.46,-46.61 463.47,-46.43 463.49,-46.29 463.49,-46.17 463.50,-46.06 463.50,-45.92"/>
    </edge>
    <edge id=":q3.q2_0" function="internal">
        <lane id=":q3.q2_0_0" index="0" disallow="pedestrian" speed="9.35" length="0.37" width="3.50" shape="446.10,-58.23 445.99,-58.24 445.91,-58.25 445.84,-58.25 445.73,-58.25"/>
    </edge>
    <edge id=":q3.q2_1" function="internal">
        <lane id=":q3.q2_1_0" index="0" disallow="pedestrian" speed="9.35" length="0.71" width="3.50" shape="445.73,-61.75 445.94,-61.75 446.09,-61.75 446.23,-61.74 446.44,-61.71"/>
    </edge>
    <edge id=":q3.q2_c0" function="crossing" crossingEdges="q3.q2.q1 q3.q1.q2">
        <lane id=":q3.q2_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="444.62,-63.65 443.94,-56.69" outlineShape="446.61,-63.46 445.93,-56.49 445.73,-54.89 445.73,-54.50 445.92,-56.39 441.94,-56.88 442.63,-63.85 445.73,-65.50 445.73,-63.50 445.92,-63.50 446.06,-63.50 446.17,-63.49 446.29,-63.49 446.43,-63.47"/>
    </edge>
    <edge id=":q3.q2_w0" function="walkingarea">
        <lane id=":q3.q2_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="445.73,-56.50 445.73,-54.50 445.93,-56.49 445.88,-56.49 445.85,-56.50 445.83,-56.50 445.80,-56.50 445.77,-56.50"/>
    </edge>
    <edge id=":q3.q2_w1" function="walkingarea">
        <lane id=":q3.q2_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="446.61,-63.46 446.81,-65.45 446.58,-65.47 446.41,-65.48 446.27,-65.49 446.13,-65.50 445.96,-65.50 445.73,-65.50 445.73,-63.50 445.92,-63.50 446.06,-63.50 446.17,-63.49 446.29,-63.49 446.43,-63.47"/>
    </edge>
    <edge id=":rE_0" function="internal">
        <lane id=":rE_0_0" index="0" disallow="pedestrian" speed="11.11" length="21.01" width="3.50" shape="246.84,205.25 241.90,205.98 237.58,208.18 233.90,211.85 230.85,216.98"/>
        <lane id=":rE_0_1" index="1" disallow="pedestrian" speed="11.11" length="25.57" width="3.50" shape="246.84,201.75 242.07,202.68 237.17,205.45 232.16,210.08 227.03,216.55"/>
    </edge>
    <edge id=":rE_2" function="internal">
        <lane id=":rE_2_0" index="0" disallow="pedestrian" speed="11.11" length="16.97" width="3.50" shape="230.85,183.02 233.90,188.15 237.58,191.82 241.90,194.02 242.84,194.16"/>
        <lane id=":rE_2_1" index="1" disallow="pedestrian" speed="11.11" length="19.10" width="3.50" shape="230.85,183.02 234.51,189.68 238.40,194.44 242.51,197.30 242.84,197.37"/>
    </edge>
    <edge id=":rE_4" function="internal">
        <lane id=":rE_4_0" index="0" disallow="pedestrian" speed="8.33" length="35.30" width="3.50" shape="230.85,183.02 233.82,191.51 234.81,200.00 233.82,208.49 230.85,216.98"/>
        <lane id=":rE_4_1" index="1" disallow="pedestrian" speed="8.33" length="35.30" width="3.50" shape="227.03,183.45 231.38,191.72 232.83,200.00 231.38,208.28 227.03,216.55"/>
    </edge>
    <edge id=":rE_6" function="internal">
        <lane id=":rE_6_0" index="0" disallow="pedestrian" speed="11.11" length="4.04" width="3.50" shape="242.84,194.16 246.84,194.75"/>
        <lane id=":rE_6_1" index="1" disallow="pedestrian" speed="11.11" length="4.10" width="3.50" shape="242.84,197.37 246.84,198.25"/>
    </edge>
    <edge id=":rE_c0" function="crossing" crossingEdges="rE_e1 e1_rE">
        <lane id=":rE_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="244.84,193.00 244.84,207.00" outlineShape="246.84,192.90 246.84,207.10 243.83,207.30 242.84,207.62 242.84,192.38 243.83,192.70"/>
    </edge>
    <edge id=":rE_w0" function="walkingarea">
        <lane id=":rE_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.16" width="4.00" shape="232.82,216.89 234.64,217.73 246.84,209.00 246.84,207.00 243.83,207.30 241.06,208.19 238.54,209.68 236.26,211.77 234.22,214.45"/>
    </edge>
    <edge id=":rE_w1" function="walkingarea">
        <lane id=":rE_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.16" width="4.00" shape="246.84,193.00 246.84,191.00 234.64,182.27 232.82,183.11 234.22,185.55 236.26,188.23 238.54,190.32 241.06,191.81 243.83,192.70"/>
    </edge>
    <edge id=":rN_0" function="internal">
        <lane id=":rN_0_0" index="0" disallow="pedestrian" speed="11.11" length="21.01" width="3.50" shape="194.75,246.84 194.02,241.90 191.82,237.58 188.15,233.90 183.02,230.85"/>
        <lane id=":rN_0_1" index="1" disallow="pedestrian" speed="11.11" length="25.57" width="3.50" shape="198.25,246.84 197.32,242.07 194.55,237.17 189.92,232.16 183.45,227.03"/>
    </edge>
    <edge id=":rN_2" function="internal">
        <lane id=":rN_2_0" index="0" disallow="pedestrian" speed="11.11" length="16.97" width="3.50" shape="216.98,230.85 211.85,233.90 208.18,237.58 205.98,241.90 205.84,242.84"/>
        <lane id=":rN_2_1" index="1" disallow="pedestrian" speed="11.11" length="19.10" width="3.50" shape="216.98,230.85 210.32,234.51 205.56,238.40 202.70,242.51 202.63,242.84"/>
    </edge>
    <edge id=":rN_4" function="internal">
        <lane id=":rN_4_0" index="0" disallow="pedestrian" speed="8.33" length="35.30" width="3.50" shape="216.98,230.85 208.49,233.82 200.00,234.81 191.51,233.82 183.02,230.85"/>
        <lane id=":rN_4_1" index="1" disallow="pedestrian" speed="8.33" length="35.30" width="3.50" shape="216.55,227.03 208.28,231.38 200.00,232.83 191.72,231.38 183.45,227.03"/>
    </edge>
    <edge id=":rN_6" function="internal">
        <lane id=":rN_6_0" index="0" disallow="pedestrian" speed="11.11" length="4.04" width="3.50" shape="205.84,242.84 205.25,246.84"/>
        <lane id=":rN_6_1" index="1" disallow="pedestrian" speed="11.11" length="4.10" width="3.50" shape="202.63,242.84 201.75,246.84"/>
    </edge>
    <edge id=":rN_c0" function="crossing" crossingEdges="rN_n1 n1_rN">
        <lane id=":rN_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="207.00,244.84 193.00,244.84" outlineShape="207.10,246.84 192.90,246.84 192.70,243.83 192.38,242.84 207.62,242.84 207.30,243.83"/>
    </edge>
    <edge id=":rN_w0" function="walkingarea">
        <lane id=":rN_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.16" width="4.00" shape="183.11,232.82 182.27,234.64 191.00,246.84 193.00,246.84 192.70,243.83 191.81,241.06 190.32,238.54 188.23,236.26 185.55,234.22"/>
    </edge>
    <edge id=":rN_w1" function="walkingarea">
        <lane id=":rN_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.16" width="4.00" shape="207.00,246.84 209.00,246.84 217.73,234.64 216.89,232.82 214.45,234.22 211.77,236.26 209.68,238.54 208.19,241.06 207.30,243.83"/>
    </edge>
    <edge id=":rS_0" function="internal">
        <lane id=":rS_0_0" index="0" disallow="pedestrian" speed="11.11" length="21.01" width="3.50" shape="205.25,153.16 205.98,158.10 208.18,162.42 211.85,166.10 216.98,169.15"/>
        <lane id=":rS_0_1" index="1" disallow="pedestrian" speed="11.11" length="25.57" width="3.50" shape="201.75,153.16 202.68,157.93 205.45,162.83 210.08,167.84 216.55,172.97"/>
    </edge>
    <edge id=":rS_2" function="internal">
        <lane id=":rS_2_0" index="0" disallow="pedestrian" speed="11.11" length="16.97" width="3.50" shape="183.02,169.15 188.15,166.10 191.82,162.42 194.02,158.10 194.16,157.16"/>
        <lane id=":rS_2_1" index="1" disallow="pedestrian" speed="11.11" length="19.10" width="3.50" shape="183.02,169.15 189.68,165.49 194.44,161.60 197.30,157.49 197.37,157.16"/>
    </edge>
    <edge id=":rS_4" function="internal">
        <lane id=":rS_4_0" index="0" disallow="pedestrian" speed="8.33" length="35.30" width="3.50" shape="183.02,169.15 191.51,166.18 200.00,165.19 208.49,166.18 216.98,169.15"/>
        <lane id=":rS_4_1" index="1" disallow="pedestrian" speed="8.33" length="35.30" width="3.50" shape="183.45,172.97 191.72,168.62 200.00,167.17 208.28,168.62 216.55,172.97"/>
    </edge>
    <edge id=":rS_6" function="internal">
        <lane id=":rS_6_0" index="0" disallow="pedestrian" speed="11.11" length="4.04" width="3.50" shape="194.16,157.16 194.75,153.16"/>
        <lane id=":rS_6_1" index="1" disallow="pedestrian" speed="11.11" length="4.10" width="3.50" shape="197.37,157.16 198.25,153.16"/>
    </edge>
    <edge id=":rS_c0" function="crossing" crossingEdges="rS_s1 s1_rS">
        <lane id=":rS_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="193.00,155.16 207.00,155.16" outlineShape="192.90,153.16 207.10,153.16 207.30,156.17 207.62,157.16 192.38,157.16 192.70,156.17"/>
    </edge>
    <edge id=":rS_w0" function="walkingarea">
        <lane id=":rS_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.16" width="4.00" shape="216.89,167.18 217.73,165.36 209.00,153.16 207.00,153.16 207.30,156.17 208.19,158.94 209.68,161.46 211.77,163.74 214.45,165.78"/>
    </edge>
    <edge id=":rS_w1" function="walkingarea">
        <lane id=":rS_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.16" width="4.00" shape="193.00,153.16 191.00,153.16 182.27,165.36 183.11,167.18 185.55,165.78 188.23,163.74 190.32,161.46 191.81,158.94 192.70,156.17"/>
    </edge>
    <edge id=":rW_0" function="internal">
        <lane id=":rW_0_0" index="0" disallow="pedestrian" speed="11.11" length="16.97" width="3.50" shape="169.15,216.98 166.10,211.85 162.42,208.18 158.10,205.98 157.16,205.84"/>
        <lane id=":rW_0_1" index="1" disallow="pedestrian" speed="11.11" length="19.10" width="3.50" shape="169.15,216.98 165.49,210.32 161.60,205.56 157.49,202.70 157.16,202.63"/>
    </edge>
    <edge id=":rW_2" function="internal">
        <lane id=":rW_2_0" index="0" disallow="pedestrian" speed="8.33" length="35.30" width="3.50" shape="169.15,216.98 166.18,208.49 165.19,200.00 166.18,191.51 169.15,183.02"/>
        <lane id=":rW_2_1" index="1" disallow="pedestrian" speed="8.33" length="35.30" width="3.50" shape="172.97,216.55 168.62,208.28 167.17,200.00 168.62,191.72 172.97,183.45"/>
    </edge>
    <edge id=":rW_6" function="internal">
        <lane id=":rW_6_0" index="0" disallow="pedestrian" speed="11.11" length="4.04" width="3.50" shape="157.16,205.84 153.16,205.25"/>
        <lane id=":rW_6_1" index="1" disallow="pedestrian" speed="11.11" length="4.10" width="3.50" shape="157.16,202.63 153.16,201.75"/>
    </edge>
    <edge id=":rW_4" function="internal">
        <lane id=":rW_4_0" index="0" disallow="pedestrian" speed="11.11" length="21.01" width="3.50" shape="153.16,194.75 158.10,194.02 162.42,191.82 166.10,188.15 169.15,183.02"/>
        <lane id=":rW_4_1" index="1" disallow="pedestrian" speed="11.11" length="25.57" width="3.50" shape="153.16,198.25 157.93,197.32 162.83,194.55 167.84,189.92 172.97,183.45"/>
    </edge>
    <edge id=":rW_c0" function="crossing" crossingEdges="rW_m1 m1_rW">
        <lane id=":rW_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="155.16,207.00 155.16,193.00" outlineShape="153.16,207.10 153.16,192.90 156.17,192.70 157.16,192.38 157.16,207.62 156.17,207.30"/>
    </edge>
    <edge id=":rW_w0" function="walkingarea">
        <lane id=":rW_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.16" width="4.00" shape="153.16,207.00 153.16,209.00 165.36,217.73 167.18,216.89 165.78,214.45 163.74,211.77 161.46,209.68 158.94,208.19 156.17,207.30"/>
    </edge>
    <edge id=":rW_w1" function="walkingarea">
        <lane id=":rW_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.16" width="4.00" shape="167.18,183.11 165.36,182.27 153.16,191.00 153.16,193.00 156.17,192.70 158.94,191.81 161.46,190.32 163.74,188.23 165.78,185.55"/>
    </edge>
    <edge id=":s1_0" function="internal">
        <lane id=":s1_0_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="194.75,88.00 193.95,82.42 191.56,78.44 187.58,76.05 186.00,75.82"/>
        <lane id=":s1_0_1" index="1" disallow="pedestrian" speed="10.72" length="22.17" width="3.50" shape="198.25,88.00 197.23,80.89 194.19,75.81 189.11,72.77 186.00,72.32"/>
    </edge>
    <edge id=":s1_2" function="internal">
        <lane id=":s1_2_0" index="0" disallow="pedestrian" speed="11.77" length="31.85" width="3.50" shape="198.25,88.00 199.48,79.36 203.19,73.19 209.36,69.48 218.00,68.25"/>
    </edge>
    <edge id=":s1_10" function="internal">
        <lane id=":s1_10_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="186.00,75.82 182.00,75.25"/>
        <lane id=":s1_10_1" index="1" disallow="pedestrian" speed="10.72" length="4.04" width="3.50" shape="186.00,72.32 182.00,71.75"/>
    </edge>
    <edge id=":s1_3" function="internal">
        <lane id=":s1_3_0" index="0" disallow="pedestrian" speed="9.55" length="20.56" width="3.50" shape="218.00,75.25 212.42,76.05 208.44,78.44 206.05,82.42 205.25,88.00"/>
        <lane id=":s1_3_1" index="1" disallow="pedestrian" speed="10.72" length="26.21" width="3.50" shape="218.00,71.75 210.89,72.77 205.81,75.81 202.77,80.89 201.75,88.00"/>
    </edge>
    <edge id=":s1_5" function="internal">
        <lane id=":s1_5_0" index="0" disallow="pedestrian" speed="13.89" length="36.10" width="3.50" shape="218.00,71.75 208.16,72.30 200.00,73.50 191.84,74.70 182.00,75.25"/>
        <lane id=":s1_5_1" index="1" disallow="pedestrian" speed="13.89" length="36.10" width="3.50" shape="218.00,71.75 182.00,71.75"/>
    </edge>
    <edge id=":s1_7" function="internal">
        <lane id=":s1_7_0" index="0" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="182.00,64.75 218.00,64.75"/>
        <lane id=":s1_7_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="182.00,68.25 218.00,68.25"/>
    </edge>
    <edge id=":s1_9" function="internal">
        <lane id=":s1_9_0" index="0" disallow="pedestrian" speed="11.77" length="31.85" width="3.50" shape="182.00,68.25 190.64,69.48 196.81,73.19 200.52,79.36 201.75,88.00"/>
    </edge>
    <edge id=":s1_c0" function="crossing" crossingEdges="s1_rS rS_s1">
        <lane id=":s1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="207.00,86.00 193.00,86.00" outlineShape="207.10,88.00 192.90,88.00 192.69,84.64 192.48,84.00 207.52,84.00 207.31,84.64"/>
    </edge>
    <edge id=":s1_c1" function="crossing" crossingEdges="s1_se se_s1">
        <lane id=":s1_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="216.00,63.00 216.00,77.00" outlineShape="218.00,63.00 218.00,77.10 214.64,77.31 214.00,77.52 214.00,63.00"/>
    </edge>
    <edge id=":s1_c2" function="crossing" crossingEdges="s1_sw sw_s1">
        <lane id=":s1_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="184.00,77.00 184.00,63.00" outlineShape="182.00,77.10 182.00,63.00 186.00,63.00 186.00,77.52 185.36,77.31"/>
    </edge>
    <edge id=":s1_w0" function="walkingarea">
        <lane id=":s1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="182.00,77.00 182.00,79.00 191.00,88.00 193.00,88.00 192.69,84.64 191.78,81.89 190.25,79.75 188.11,78.22 185.36,77.31"/>
    </edge>
    <edge id=":s1_w1" function="walkingarea">
        <lane id=":s1_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="207.00,88.00 209.00,88.00 218.00,79.00 218.00,77.00 214.64,77.31 211.89,78.22 209.75,79.75 208.22,81.89 207.31,84.64"/>
    </edge>
    <edge id=":s1_w2" function="walkingarea">
        <lane id=":s1_w2_0" index="0" allow="pedestrian" speed="2.78" length="23.42" width="4.00" shape="214.00,63.00 218.00,63.00 218.00,61.00 182.00,61.00 182.00,63.00 186.00,63.00"/>
    </edge>
    <edge id=":se_0" function="internal">
        <lane id=":se_0_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="324.75,88.00 323.95,82.42 321.56,78.44 317.58,76.05 316.00,75.82"/>
    </edge>
    <edge id=":se_1" function="internal">
        <lane id=":se_1_0" index="0" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="324.75,88.00 324.75,52.00"/>
        <lane id=":se_1_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="328.25,88.00 328.25,52.00"/>
    </edge>
    <edge id=":se_3" function="internal">
        <lane id=":se_3_0" index="0" disallow="pedestrian" speed="11.77" length="6.07" width="3.50" shape="328.25,88.00 329.11,81.99"/>
    </edge>
    <edge id=":se_16" function="internal">
        <lane id=":se_16_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="316.00,75.82 312.00,75.25"/>
    </edge>
    <edge id=":se_17" function="internal">
        <lane id=":se_17_0" index="0" disallow="pedestrian" speed="11.77" length="25.78" width="3.50" shape="329.11,81.99 329.48,79.36 333.19,73.19 339.36,69.48 348.00,68.25"/>
    </edge>
    <edge id=":se_4" function="internal">
        <lane id=":se_4_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="348.00,75.25 342.42,76.05 338.44,78.44 336.05,82.42 335.82,84.00"/>
    </edge>
    <edge id=":se_5" function="internal">
        <lane id=":se_5_0" index="0" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="348.00,75.25 312.00,75.25"/>
        <lane id=":se_5_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="348.00,71.75 312.00,71.75"/>
    </edge>
    <edge id=":se_7" function="internal">
        <lane id=":se_7_0" index="0" disallow="pedestrian" speed="11.77" length="6.07" width="3.50" shape="348.00,71.75 341.99,70.89"/>
    </edge>
    <edge id=":se_18" function="internal">
        <lane id=":se_18_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="335.82,84.00 335.25,88.00"/>
    </edge>
    <edge id=":se_19" function="internal">
        <lane id=":se_19_0" index="0" disallow="pedestrian" speed="11.77" length="25.78" width="3.50" shape="341.99,70.89 339.36,70.52 333.19,66.81 329.48,60.64 328.25,52.00"/>
    </edge>
    <edge id=":se_8" function="internal">
        <lane id=":se_8_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="335.25,52.00 336.05,57.58 338.44,61.56 342.42,63.95 344.00,64.18"/>
    </edge>
    <edge id=":se_9" function="internal">
        <lane id=":se_9_0" index="0" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="335.25,52.00 335.25,88.00"/>
        <lane id=":se_9_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="331.75,52.00 331.75,88.00"/>
    </edge>
    <edge id=":se_11" function="internal">
        <lane id=":se_11_0" index="0" disallow="pedestrian" speed="11.77" length="6.07" width="3.50" shape="331.75,52.00 330.89,58.01"/>
    </edge>
    <edge id=":se_20" function="internal">
        <lane id=":se_20_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="344.00,64.18 348.00,64.75"/>
    </edge>
    <edge id=":se_21" function="internal">
        <lane id=":se_21_0" index="0" disallow="pedestrian" speed="11.77" length="25.78" width="3.50" shape="330.89,58.01 330.52,60.64 326.81,66.81 320.64,70.52 312.00,71.75"/>
    </edge>
    <edge id=":se_12" function="internal">
        <lane id=":se_12_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="312.00,64.75 317.58,63.95 321.56,61.56 323.95,57.58 324.18,56.00"/>
    </edge>
    <edge id=":se_13" function="internal">
        <lane id=":se_13_0" index="0" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="312.00,64.75 348.00,64.75"/>
        <lane id=":se_13_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="312.00,68.25 348.00,68.25"/>
    </edge>
    <edge id=":se_15" function="internal">
        <lane id=":se_15_0" index="0" disallow="pedestrian" speed="11.77" length="6.07" width="3.50" shape="312.00,68.25 318.01,69.11"/>
    </edge>
    <edge id=":se_22" function="internal">
        <lane id=":se_22_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="324.18,56.00 324.75,52.00"/>
    </edge>
    <edge id=":se_23" function="internal">
        <lane id=":se_23_0" index="0" disallow="pedestrian" speed="11.77" length="25.78" width="3.50" shape="318.01,69.11 320.64,69.48 326.81,73.19 330.52,79.36 331.75,88.00"/>
    </edge>
    <edge id=":se_c0" function="crossing" crossingEdges="se_e1 e1_se">
        <lane id=":se_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="337.00,86.00 323.00,86.00" outlineShape="337.00,88.00 323.00,88.00 322.69,84.64 322.48,84.00 337.52,84.00 337.31,84.64"/>
    </edge>
    <edge id=":se_c1" function="crossing" crossingEdges="se_q1 q1_se">
        <lane id=":se_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="346.00,63.00 346.00,77.00" outlineShape="348.00,63.00 348.00,77.10 344.64,77.31 344.00,77.52 344.00,62.48 344.64,62.69"/>
    </edge>
    <edge id=":se_c2" function="crossing" crossingEdges="se_q2 q2_se">
        <lane id=":se_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="323.00,54.00 337.00,54.00" outlineShape="323.00,52.00 337.00,52.00 337.31,55.36 337.52,56.00 322.48,56.00 322.69,55.36"/>
    </edge>
    <edge id=":se_c3" function="crossing" crossingEdges="se_s1 s1_se">
        <lane id=":se_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="314.00,77.00 314.00,63.00" outlineShape="312.00,77.10 312.00,63.00 315.36,62.69 316.00,62.48 316.00,77.52 315.36,77.31"/>
    </edge>
    <edge id=":se_w0" function="walkingarea">
        <lane id=":se_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="312.00,77.00 312.00,79.00 321.00,88.00 323.00,88.00 322.69,84.64 321.78,81.89 320.25,79.75 318.11,78.22 315.36,77.31"/>
    </edge>
    <edge id=":se_w1" function="walkingarea">
        <lane id=":se_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="337.00,88.00 339.00,88.00 348.00,79.00 348.00,77.00 344.64,77.31 341.89,78.22 339.75,79.75 338.22,81.89 337.31,84.64"/>
    </edge>
    <edge id=":se_w2" function="walkingarea">
        <lane id=":se_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="348.00,63.00 348.00,61.00 339.00,52.00 337.00,52.00 337.31,55.36 338.22,58.11 339.75,60.25 341.89,61.78 344.64,62.69"/>
    </edge>
    <edge id=":se_w3" function="walkingarea">
        <lane id=":se_w3_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="323.00,52.00 321.00,52.00 312.00,61.00 312.00,63.00 315.36,62.69 318.11,61.78 320.25,60.25 321.78,58.11 322.69,55.36"/>
    </edge>
    <edge id=":sw_0" function="internal">
        <lane id=":sw_0_0" index="0" disallow="pedestrian" speed="8.30" length="17.05" width="3.50" shape="64.75,90.17 63.91,83.93 61.39,80.52 57.19,79.94 55.07,80.75"/>
    </edge>
    <edge id=":sw_1" function="internal">
        <lane id=":sw_1_0" index="0" disallow="pedestrian" speed="13.03" length="39.27" width="3.50" shape="64.75,90.17 66.20,79.05 70.56,71.11 77.83,66.34 88.00,64.75"/>
        <lane id=":sw_1_1" index="1" disallow="pedestrian" speed="12.09" length="33.62" width="3.50" shape="68.25,90.17 69.48,80.58 73.19,73.73 79.36,69.62 88.00,68.25"/>
    </edge>
    <edge id=":sw_9" function="internal">
        <lane id=":sw_9_0" index="0" disallow="pedestrian" speed="8.30" length="4.04" width="3.50" shape="55.07,80.75 51.30,82.19"/>
    </edge>
    <edge id=":sw_3" function="internal">
        <lane id=":sw_3_0" index="0" disallow="pedestrian" speed="9.93" length="18.31" width="3.50" shape="88.00,75.25 82.42,76.18 78.44,78.98 76.05,83.64 75.74,86.17"/>
        <lane id=":sw_3_1" index="1" disallow="pedestrian" speed="11.06" length="23.95" width="3.50" shape="88.00,71.75 80.89,72.90 75.81,76.36 72.77,82.11 72.25,86.17"/>
    </edge>
    <edge id=":sw_5" function="internal">
        <lane id=":sw_5_0" index="0" disallow="pedestrian" speed="12.50" length="38.53" width="3.50" shape="88.00,71.75 77.17,72.71 67.32,75.18 58.63,78.54 51.30,82.19"/>
    </edge>
    <edge id=":sw_10" function="internal">
        <lane id=":sw_10_0" index="0" disallow="pedestrian" speed="9.93" length="4.03" width="3.50" shape="75.74,86.17 75.25,90.17"/>
        <lane id=":sw_10_1" index="1" disallow="pedestrian" speed="11.06" length="4.03" width="3.50" shape="72.25,86.17 71.75,90.17"/>
    </edge>
    <edge id=":sw_6" function="internal">
        <lane id=":sw_6_0" index="0" disallow="pedestrian" speed="12.50" length="40.83" width="3.50" shape="49.63,79.12 57.22,74.85 66.48,70.14 76.91,66.32 88.00,64.75"/>
        <lane id=":sw_6_1" index="1" disallow="pedestrian" speed="12.50" length="40.83" width="3.50" shape="49.63,79.12 57.22,75.40 66.48,71.89 76.91,69.27 88.00,68.25"/>
    </edge>
    <edge id=":sw_8" function="internal">
        <lane id=":sw_8_0" index="0" disallow="pedestrian" speed="10.03" length="31.48" width="3.50" shape="49.63,79.12 58.17,76.14 65.21,77.03 69.99,81.73 71.75,90.17"/>
    </edge>
    <edge id=":sw_c0" function="crossing" crossingEdges="sw_w1 w1_sw">
        <lane id=":sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="77.00,88.17 63.00,88.17" outlineShape="77.10,90.17 63.00,90.17 62.70,86.56 62.56,86.17 77.30,86.17"/>
    </edge>
    <edge id=":sw_c1" function="crossing" crossingEdges="sw_s1 s1_sw">
        <lane id=":sw_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="86.00,63.00 86.00,77.00" outlineShape="88.00,63.00 88.00,77.10 84.64,77.37 84.00,77.62 84.00,63.17"/>
    </edge>
    <edge id=":sw_c2" function="crossing" crossingEdges="sw_t0 t0_sw">
        <lane id=":sw_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="53.90,82.77 50.55,76.62" outlineShape="52.14,83.73 48.79,77.58 52.25,75.57 55.86,82.20 55.46,82.26"/>
    </edge>
    <edge id=":sw_w0" function="walkingarea">
        <lane id=":sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.99" width="4.00" shape="52.14,83.73 53.10,85.48 61.00,90.17 63.00,90.17 62.70,86.56 61.79,83.96 60.29,82.38 58.17,81.81 55.46,82.26"/>
    </edge>
    <edge id=":sw_w1" function="walkingarea">
        <lane id=":sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.83" width="4.00" shape="77.00,90.17 79.00,90.17 88.00,79.00 88.00,77.00 84.64,77.37 81.89,78.46 79.75,80.29 78.22,82.86 77.31,86.15"/>
    </edge>
    <edge id=":sw_w2" function="walkingarea">
        <lane id=":sw_w2_0" index="0" allow="pedestrian" speed="2.78" length="27.52" width="4.00" shape="88.00,63.00 88.00,61.00 82.16,61.77 75.09,63.78 67.46,66.62 59.93,69.85 53.16,73.07 47.83,75.83 48.79,77.58 56.62,73.02 62.47,69.35 67.44,66.54 72.62,64.55 79.11,63.38"/>
    </edge>
    <edge id=":t0_0" function="internal">
        <lane id=":t0_0_0" index="0" disallow="pedestrian" speed="7.00" length="19.32" width="3.50" shape="-18.43,131.75,-2.59 -23.23,130.15,-1.90 -25.66,126.34,-1.29 -25.35,121.84,-0.68 -21.90,118.14"/>
    </edge>
    <edge id=":t0_1" function="internal">
        <lane id=":t0_1_0" index="0" disallow="pedestrian" speed="6.53" length="2.61" width="3.50" shape="-20.23,121.21 -22.39,122.62,-0.41"/>
    </edge>
    <edge id=":t0_2" function="internal">
        <lane id=":t0_2_0" index="0" disallow="pedestrian" speed="6.53" length="13.97" width="3.50" shape="-22.39,122.62,-0.41 -24.96,124.29,-0.89 -26.23,126.49,-1.29 -24.06,127.81,-1.70 -18.43,128.25,-2.59"/>
    </edge>
    <edge id=":t0_c0" function="crossing" crossingEdges="t0_m1 m1_t0">
        <lane id=":t0_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-20.42,126.50,-2.35 -20.42,133.50,-2.35" outlineShape="-18.42,126.40,-2.35 -18.42,133.60,-2.35 -18.43,133.62,-2.59 -18.43,133.50,-2.59 -18.42,133.50,-2.35 -21.12,132.44,-2.22 -22.18,131.10,-2.01 -22.42,130.81,-2.35 -22.42,125.72,-2.35 -20.89,123.66,-0.52 -21.27,123.89,-0.65 -22.34,124.83,-1.07 -22.59,125.56,-1.29 -22.02,126.08,-1.52 -21.45,126.21,-1.69"/>
    </edge>
    <edge id=":t0_w0" function="walkingarea">
        <lane id=":t0_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.20" width="4.00" shape="-22.74,116.60 -23.70,114.84 -25.97,117.55,-0.37 -26.68,121.71,-0.80 -26.07,126.45,-1.29 -24.34,130.90,-1.79 -21.72,134.21,-2.22 -18.43,135.50,-2.59 -18.43,133.50,-2.59 -18.42,133.50,-2.35 -21.12,132.44,-2.22 -23.27,129.74,-1.79 -24.68,126.09,-1.29 -25.18,122.22,-0.80 -24.60,118.82,-0.37"/>
    </edge>
    <edge id=":t0_w1" function="walkingarea">
        <lane id=":t0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.47" width="4.00" shape="-18.42,126.50,-2.35 -18.43,126.50,-2.59 -18.43,124.50,-2.59 -18.43,124.50 -19.39,122.74 -21.27,123.89,-0.65 -22.34,124.83,-1.07 -22.59,125.56,-1.29 -22.02,126.08,-1.52 -20.64,126.40,-1.94"/>
    </edge>
    <edge id=":w1_0" function="internal">
        <lane id=":w1_0_0" index="0" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="64.75,218.00 64.75,182.00"/>
        <lane id=":w1_0_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="68.25,218.00 68.25,182.00"/>
    </edge>
    <edge id=":w1_2" function="internal">
        <lane id=":w1_2_0" index="0" disallow="pedestrian" speed="11.77" length="6.07" width="3.50" shape="68.25,218.00 69.11,211.99"/>
    </edge>
    <edge id=":w1_9" function="internal">
        <lane id=":w1_9_0" index="0" disallow="pedestrian" speed="11.77" length="25.78" width="3.50" shape="69.11,211.99 69.48,209.36 73.19,203.19 79.36,199.48 88.00,198.25"/>
    </edge>
    <edge id=":w1_3" function="internal">
        <lane id=":w1_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="88.00,205.25 82.42,206.05 78.44,208.44 76.05,212.42 75.82,214.00"/>
        <lane id=":w1_3_1" index="1" disallow="pedestrian" speed="10.72" length="22.17" width="3.50" shape="88.00,201.75 80.89,202.77 75.81,205.81 72.77,210.89 72.32,214.00"/>
    </edge>
    <edge id=":w1_5" function="internal">
        <lane id=":w1_5_0" index="0" disallow="pedestrian" speed="11.77" length="27.81" width="3.50" shape="88.00,201.75 79.36,200.52 73.19,196.81 69.48,190.64 68.82,186.00"/>
    </edge>
    <edge id=":w1_10" function="internal">
        <lane id=":w1_10_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="75.82,214.00 75.25,218.00"/>
        <lane id=":w1_10_1" index="1" disallow="pedestrian" speed="10.72" length="4.04" width="3.50" shape="72.32,214.00 71.75,218.00"/>
    </edge>
    <edge id=":w1_11" function="internal">
        <lane id=":w1_11_0" index="0" disallow="pedestrian" speed="11.77" length="4.04" width="3.50" shape="68.82,186.00 68.25,182.00"/>
    </edge>
    <edge id=":w1_6" function="internal">
        <lane id=":w1_6_0" index="0" disallow="pedestrian" speed="9.55" length="16.52" width="3.50" shape="75.25,182.00 76.05,187.58 78.44,191.56 82.42,193.95 84.00,194.18"/>
    </edge>
    <edge id=":w1_7" function="internal">
        <lane id=":w1_7_0" index="0" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="75.25,182.00 75.25,218.00"/>
        <lane id=":w1_7_1" index="1" disallow="pedestrian" speed="13.89" length="36.00" width="3.50" shape="71.75,182.00 71.75,218.00"/>
    </edge>
    <edge id=":w1_12" function="internal">
        <lane id=":w1_12_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" width="3.50" shape="84.00,194.18 88.00,194.75"/>
    </edge>
    <edge id=":w1_c0" function="crossing" crossingEdges="w1_nw nw_w1">
        <lane id=":w1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="77.00,216.00 63.00,216.00" outlineShape="77.10,218.00 63.00,218.00 63.00,214.00 77.52,214.00 77.31,214.64"/>
    </edge>
    <edge id=":w1_c1" function="crossing" crossingEdges="w1_m1 m1_w1">
        <lane id=":w1_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="86.00,193.00 86.00,207.00" outlineShape="88.00,192.90 88.00,207.10 84.64,207.31 84.00,207.52 84.00,192.48 84.64,192.69"/>
    </edge>
    <edge id=":w1_c2" function="crossing" crossingEdges="w1_sw sw_w1">
        <lane id=":w1_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="63.00,184.00 77.00,184.00" outlineShape="63.00,182.00 77.10,182.00 77.31,185.36 77.52,186.00 63.00,186.00"/>
    </edge>
    <edge id=":w1_w0" function="walkingarea">
        <lane id=":w1_w0_0" index="0" allow="pedestrian" speed="2.78" length="23.42" width="4.00" shape="63.00,186.00 63.00,182.00 61.00,182.00 61.00,218.00 63.00,218.00 63.00,214.00"/>
    </edge>
    <edge id=":w1_w1" function="walkingarea">
        <lane id=":w1_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="77.00,218.00 79.00,218.00 88.00,209.00 88.00,207.00 84.64,207.31 81.89,208.22 79.75,209.75 78.22,211.89 77.31,214.64"/>
    </edge>
    <edge id=":w1_w2" function="walkingarea">
        <lane id=":w1_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="88.00,193.00 88.00,191.00 79.00,182.00 77.00,182.00 77.31,185.36 78.22,188.11 79.75,190.25 81.89,191.78 84.64,192.69"/>
    </edge>
    <edge id=":x1.d1_0" function="internal">
        <lane id=":x1.d1_0_0" index="0" disallow="pedestrian" speed="9.35" length="0.75" width="3.50" shape="460.48,344.84 460.49,345.06 460.49,345.21 460.48,345.37 460.46,345.59"/>
    </edge>
    <edge id=":x1.d1_1" function="internal">
        <lane id=":x1.d1_1_0" index="0" disallow="pedestrian" speed="9.35" length="0.39" width="3.50" shape="456.97,345.30 456.98,345.18 456.99,345.11 456.99,345.03 456.98,344.91"/>
    </edge>
    <edge id=":x1.d1_c0" function="crossing" crossingEdges="x1.d1.five x1.five.d1">
        <lane id=":x1.d1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="455.28,346.95 462.27,346.80" outlineShape="455.23,344.95 462.23,344.80 464.20,345.90 464.22,345.66 464.23,345.48 464.24,345.33 464.24,345.18 464.24,345.00 464.23,344.76 462.33,344.80 462.32,348.80 455.32,348.95 453.65,345.02 455.23,345.15 455.24,345.05"/>
    </edge>
    <edge id=":x1.d1_w0" function="walkingarea">
        <lane id=":x1.d1_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="462.20,345.74 464.20,345.90 464.22,345.66 464.23,345.48 464.24,345.33 464.24,345.18 464.24,345.00 464.23,344.76 462.23,344.80 462.24,345.00 462.24,345.15 462.24,345.27 462.23,345.39 462.22,345.54"/>
    </edge>
    <edge id=":x1.d1_w1" function="walkingarea">
        <lane id=":x1.d1_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="455.23,344.95 453.24,344.99 455.23,345.15 455.23,345.11 455.23,345.08 455.24,345.05 455.24,345.02 455.24,344.99"/>
    </edge>
    <edge id=":x1.five_0" function="internal">
        <lane id=":x1.five_0_0" index="0" disallow="pedestrian" speed="9.35" length="0.39" width="3.50" shape="444.88,331.77 444.77,331.76 444.69,331.75 444.61,331.75 444.49,331.75"/>
    </edge>
    <edge id=":x1.five_1" function="internal">
        <lane id=":x1.five_1_0" index="0" disallow="pedestrian" speed="9.35" length="0.75" width="3.50" shape="444.49,328.25 444.72,328.25 444.87,328.25 445.02,328.27 445.25,328.29"/>
    </edge>
    <edge id=":x1.five_c0" function="crossing" crossingEdges="x1.five.d1 x1.d1.five">
        <lane id=":x1.five_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="443.44,326.34 442.71,333.30" outlineShape="445.43,326.55 444.70,333.51 444.49,335.09 444.49,335.50 444.70,333.51 440.72,333.10 441.45,326.13 444.49,324.50 444.49,326.50 444.69,326.50 444.84,326.50 444.96,326.51 445.08,326.51 445.23,326.53"/>
    </edge>
    <edge id=":x1.five_w0" function="walkingarea">
        <lane id=":x1.five_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="444.49,333.50 444.49,335.50 444.70,333.51 444.66,333.51 444.62,333.50 444.60,333.50 444.57,333.50 444.54,333.50"/>
    </edge>
    <edge id=":x1.five_w1" function="walkingarea">
        <lane id=":x1.five_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="445.43,326.55 445.63,324.56 445.39,324.53 445.21,324.52 445.07,324.51 444.92,324.50 444.74,324.50 444.49,324.50 444.49,326.50 444.69,326.50 444.84,326.50 444.96,326.51 445.08,326.51 445.23,326.53"/>
    </edge>
    <edge id=":y1.d1_0" function="internal">
        <lane id=":y1.d1_0_0" index="0" disallow="pedestrian" speed="9.35" length="0.75" width="3.50" shape="345.59,460.46 345.37,460.48 345.21,460.49 345.06,460.49 344.84,460.48"/>
    </edge>
    <edge id=":y1.d1_1" function="internal">
        <lane id=":y1.d1_1_0" index="0" disallow="pedestrian" speed="9.35" length="0.39" width="3.50" shape="344.91,456.98 345.03,456.99 345.11,456.99 345.18,456.98 345.30,456.97"/>
    </edge>
    <edge id=":y1.d1_c0" function="crossing" crossingEdges="y1_d1 d1_y1">
        <lane id=":y1.d1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="343.16,455.39 343.74,462.37" outlineShape="345.15,455.23 345.74,462.20 344.76,464.23 345.00,464.24 345.18,464.24 345.33,464.24 345.48,464.23 345.66,464.22 345.90,464.20 345.74,462.20 341.75,462.54 341.17,455.56 344.98,453.65 344.95,455.23 345.05,455.24"/>
    </edge>
    <edge id=":y1.d1_w0" function="walkingarea">
        <lane id=":y1.d1_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="344.80,462.23 344.76,464.23 345.00,464.24 345.18,464.24 345.33,464.24 345.48,464.23 345.66,464.22 345.90,464.20 345.74,462.20 345.54,462.22 345.39,462.23 345.27,462.24 345.15,462.24 345.00,462.24"/>
    </edge>
    <edge id=":y1.d1_w1" function="walkingarea">
        <lane id=":y1.d1_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="345.15,455.23 344.99,453.24 344.95,455.23 344.99,455.24 345.02,455.24 345.05,455.24 345.08,455.23 345.11,455.23"/>
    </edge>
    <edge id=":y1.five_0" function="internal">
        <lane id=":y1.five_0_0" index="0" disallow="pedestrian" speed="9.35" length="0.75" width="3.50" shape="328.29,445.25 328.27,445.02 328.25,444.87 328.25,444.72 328.25,444.49"/>
    </edge>
    <edge id=":y1.five_1" function="internal">
        <lane id=":y1.five_1_0" index="0" disallow="pedestrian" speed="9.35" length="0.39" width="3.50" shape="331.75,444.49 331.75,444.61 331.75,444.69 331.76,444.77 331.77,444.88"/>
    </edge>
    <edge id=":y1.five_c0" function="crossing" crossingEdges="y1.five.d1 y1.d1.five">
        <lane id=":y1.five_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="333.30,442.71 326.34,443.44" outlineShape="333.51,444.70 326.55,445.43 324.50,444.49 324.50,444.74 324.50,444.92 324.51,445.07 324.52,445.21 324.53,445.39 324.56,445.63 326.45,445.44 326.13,441.45 333.10,440.72 335.09,444.49 333.50,444.49 333.50,444.60"/>
    </edge>
    <edge id=":y1.five_w0" function="walkingarea">
        <lane id=":y1.five_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="326.50,444.49 324.50,444.49 324.50,444.74 324.50,444.92 324.51,445.07 324.52,445.21 324.53,445.39 324.56,445.63 326.55,445.43 326.53,445.23 326.51,445.08 326.51,444.96 326.50,444.84 326.50,444.69"/>
    </edge>
    <edge id=":y1.five_w1" function="walkingarea">
        <lane id=":y1.five_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="333.51,444.70 335.50,444.49 333.50,444.49 333.50,444.54 333.50,444.57 333.50,444.60 333.50,444.62 333.51,444.66"/>
    </edge>

    <edge id="d1_five" from="d1" to="five" priority="1">
        <lane id="d1_five_0" index="0" allow="pedestrian" speed="11.11" length="126.57" width="2.00" shape="432.07,438.43 342.57,348.94"/>
        <lane id="d1_five_1" index="1" disallow="pedestrian" speed="11.11" length="126.57" width="3.50" shape="434.01,436.49 344.52,346.99"/>
    </edge>
    <edge id="d1_x1" from="d1" to="x1.d1" priority="1">
        <lane id="d1_x1_0" index="0" allow="pedestrian" speed="11.11" length="84.06" width="2.00" shape="447.25,428.84 454.23,345.07"/>
        <lane id="d1_x1_1" index="1" disallow="pedestrian" speed="11.11" length="84.06" width="3.50" shape="449.99,429.07 456.97,345.30"/>
    </edge>
    <edge id="d1_y1" from="d1" to="y1.d1" priority="1">
        <lane id="d1_y1_0" index="0" allow="pedestrian" speed="11.11" length="84.06" width="2.00" shape="429.59,456.22 345.82,463.20"/>
        <lane id="d1_y1_1" index="1" disallow="pedestrian" speed="11.11" length="84.06" width="3.50" shape="429.36,453.48 345.59,460.46"/>
    </edge>
    <edge id="e1_five" from="e1" to="five" priority="2">
        <lane id="e1_five_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="338.00,218.00 338.00,312.00"/>
        <lane id="e1_five_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="335.25,218.00 335.25,312.00"/>
        <lane id="e1_five_2" index="2" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="331.75,218.00 331.75,312.00"/>
    </edge>
    <edge id="e1_rE" from="e1" to="rE" priority="3">
        <lane id="e1_rE_0" index="0" allow="pedestrian" speed="13.89" length="65.16" width="2.00" shape="312.00,208.00 246.84,208.00"/>
        <lane id="e1_rE_1" index="1" disallow="pedestrian" speed="13.89" length="65.16" width="3.50" shape="312.00,205.25 246.84,205.25"/>
        <lane id="e1_rE_2" index="2" disallow="pedestrian" speed="13.89" length="65.16" width="3.50" shape="312.00,201.75 246.84,201.75"/>
    </edge>
    <edge id="e1_se" from="e1" to="se" priority="2">
        <lane id="e1_se_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="322.00,182.00 322.00,88.00"/>
        <lane id="e1_se_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="324.75,182.00 324.75,88.00"/>
        <lane id="e1_se_2" index="2" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="328.25,182.00 328.25,88.00"/>
    </edge>
    <edge id="five_d1" from="five" to="d1" priority="1">
        <lane id="five_d1_0" index="0" allow="pedestrian" speed="11.11" length="126.57" width="2.00" shape="348.94,342.57 438.43,432.07"/>
        <lane id="five_d1_1" index="1" disallow="pedestrian" speed="11.11" length="126.57" width="3.50" shape="346.99,344.52 436.49,434.01"/>
    </edge>
    <edge id="five_e1" from="five" to="e1" priority="2">
        <lane id="five_e1_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="322.00,312.00 322.00,218.00"/>
        <lane id="five_e1_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="324.75,312.00 324.75,218.00"/>
        <lane id="five_e1_2" index="2" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="328.25,312.00 328.25,218.00"/>
    </edge>
    <edge id="five_n1" from="five" to="n1" priority="2">
        <lane id="five_n1_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="312.00,338.00 218.00,338.00"/>
        <lane id="five_n1_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="312.00,335.25 218.00,335.25"/>
        <lane id="five_n1_2" index="2" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="312.00,331.75 218.00,331.75"/>
    </edge>
    <edge id="five_x1" from="five" to="x1.five" priority="1">
        <lane id="five_x1_0" index="0" allow="pedestrian" speed="11.11" length="92.22" width="2.00" shape="352.28,325.50 444.49,325.50"/>
        <lane id="five_x1_1" index="1" disallow="pedestrian" speed="11.11" length="92.22" width="3.50" shape="352.28,328.25 444.49,328.25"/>
    </edge>
    <edge id="five_y1" from="five" to="y1.five" priority="1">
        <lane id="five_y1_0" index="0" allow="pedestrian" speed="11.11" length="92.22" width="2.00" shape="334.50,352.28 334.50,444.49"/>
        <lane id="five_y1_1" index="1" disallow="pedestrian" speed="11.11" length="92.22" width="3.50" shape="331.75,352.28 331.75,444.49"/>
    </edge>
    <edge id="m1_rW" from="m1" to="rW" priority="3">
        <lane id="m1_rW_0" index="0" allow="pedestrian" speed="13.89" length="9.74" width="2.00" shape="143.42,192.00 153.16,192.00"/>
        <lane id="m1_rW_1" index="1" disallow="pedestrian" speed="13.89" length="9.74" width="3.50" shape="143.42,194.75 153.16,194.75"/>
        <lane id="m1_rW_2" index="2" disallow="pedestrian" speed="13.89" length="9.74" width="3.50" shape="143.42,198.25 153.16,198.25"/>
    </edge>
    <edge id="m1_t0" from="m1" to="t0" priority="1" shape="130.00,200.00 125.00,160.00 110.00,130.00,-6.00 10.00,130.00,-6.00 -40.00,130.00">
        <lane id="m1_t0_0" index="0" allow="pedestrian" speed="11.11" length="179.37" width="2.00" shape="123.21,181.95 120.63,161.32 107.22,134.50,-6.00 10.00,134.50,-6.00 -18.43,134.50,-2.59"/>
        <lane id="m1_t0_1" index="1" disallow="pedestrian" speed="11.11" length="179.37" width="3.50" shape="125.94,181.60 123.30,160.51 108.92,131.75,-6.00 10.00,131.75,-6.00 -18.43,131.75,-2.59"/>
    </edge>
    <edge id="m1_w1" from="m1" to="w1" priority="3">
        <lane id="m1_w1_0" index="0" allow="pedestrian" speed="13.89" length="26.33" width="2.00" shape="114.33,208.00 88.00,208.00"/>
        <lane id="m1_w1_1" index="1" disallow="pedestrian" speed="13.89" length="26.33" width="3.50" shape="114.33,205.25 88.00,205.25"/>
        <lane id="m1_w1_2" index="2" disallow="pedestrian" speed="13.89" length="26.33" width="3.50" shape="114.33,201.75 88.00,201.75"/>
    </edge>
    <edge id="n1_five" from="n1" to="five" priority="2">
        <lane id="n1_five_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="218.00,322.00 312.00,322.00"/>
        <lane id="n1_five_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="218.00,324.75 312.00,324.75"/>
        <lane id="n1_five_2" index="2" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="218.00,328.25 312.00,328.25"/>
    </edge>
    <edge id="n1_nw" from="n1" to="nw.n1" priority="2">
        <lane id="n1_nw_0" index="0" allow="pedestrian" speed="13.89" length="97.56" width="2.00" shape="182.00,338.00 84.44,338.00"/>
        <lane id="n1_nw_1" index="1" disallow="pedestrian" speed="13.89" length="97.56" width="3.50" shape="182.00,335.25 84.44,335.25"/>
        <lane id="n1_nw_2" index="2" disallow="pedestrian" speed="13.89" length="97.56" width="3.50" shape="182.00,331.75 84.44,331.75"/>
    </edge>
    <edge id="n1_rN" from="n1" to="rN" priority="3">
        <lane id="n1_rN_0" index="0" allow="pedestrian" speed="13.89" length="65.16" width="2.00" shape="192.00,312.00 192.00,246.84"/>
        <lane id="n1_rN_1" index="1" disallow="pedestrian" speed="13.89" length="65.16" width="3.50" shape="194.75,312.00 194.75,246.84"/>
        <lane id="n1_rN_2" index="2" disallow="pedestrian" speed="13.89" length="65.16" width="3.50" shape="198.25,312.00 198.25,246.84"/>
    </edge>
    <edge id="nw.n1.w1" from="nw.n1" to="nw.w1" priority="2" shape="84.00,330.00 81.27,329.73 78.64,328.93 76.22,327.64 74.10,325.90 72.36,323.78 71.07,321.36 70.27,318.73 70.00,316.00">
        <lane id="nw.n1.w1_0" index="0" allow="pedestrian" speed="6.20" length="27.96" width="2.00" shape="82.77,337.92 79.70,337.61 75.57,336.36 71.76,334.33 68.42,331.58 65.67,328.24 63.64,324.43 62.39,320.30 62.08,317.23"/>
        <lane id="nw.n1.w1_1" index="1" disallow="pedestrian" speed="6.20" length="27.96" width="3.50" shape="83.04,335.18 80.24,334.90 76.62,333.80 73.29,332.03 70.37,329.63 67.97,326.71 66.20,323.38 65.10,319.76 64.82,316.96"/>
        <lane id="nw.n1.w1_2" index="2" disallow="pedestrian" speed="6.20" length="27.96" width="3.50" shape="83.39,331.70 80.93,331.45 77.97,330.55 75.24,329.10 72.86,327.14 70.90,324.76 69.45,322.03 68.55,319.07 68.30,316.61"/>
    </edge>
    <edge id="nw.w1.n1" from="nw.w1" to="nw.n1" priority="2" shape="70.00,316.00 70.27,318.73 71.07,321.36 72.36,323.78 74.10,325.90 76.22,327.64 78.64,328.93 81.27,329.73 84.00,330.00">
        <lane id="nw.w1.n1_0" index="0" allow="pedestrian" speed="6.20" length="14.18" width="2.00" shape="78.00,315.65 78.15,317.16 78.50,318.29 79.05,319.32 79.78,320.22 80.68,320.95 81.71,321.50 82.84,321.85 84.35,322.00"/>
        <lane id="nw.w1.n1_1" index="1" disallow="pedestrian" speed="6.20" length="14.18" width="3.50" shape="75.27,315.93 75.44,317.70 75.94,319.34 76.75,320.85 77.83,322.17 79.15,323.25 80.66,324.06 82.30,324.56 84.07,324.73"/>
        <lane id="nw.w1.n1_2" index="2" disallow="pedestrian" speed="6.20" length="14.18" width="3.50" shape="71.79,316.27 71.99,318.39 72.69,320.69 73.82,322.80 75.34,324.66 77.20,326.18 79.31,327.31 81.61,328.01 83.73,328.21"/>
    </edge>
    <edge id="nw_n1" from="nw.n1" to="n1" priority="2">
        <lane id="nw_n1_0" index="0" allow="pedestrian" speed="13.89" length="97.56" width="2.00" shape="84.44,322.00 182.00,322.00"/>
        <lane id="nw_n1_1" index="1" disallow="pedestrian" speed="13.89" length="97.56" width="3.50" shape="84.44,324.75 182.00,324.75"/>
        <lane id="nw_n1_2" index="2" disallow="pedestrian" speed="13.89" length="97.56" width="3.50" shape="84.44,328.25 182.00,328.25"/>
    </edge>
    <edge id="nw_w1" from="nw.w1" to="w1" priority="2">
        <lane id="nw_w1_0" index="0" allow="pedestrian" speed="13.89" length="97.56" width="2.00" shape="62.00,315.56 62.00,218.00"/>
        <lane id="nw_w1_1" index="1" disallow="pedestrian" speed="13.89" length="97.56" width="3.50" shape="64.75,315.56 64.75,218.00"/>
        <lane id="nw_w1_2" index="2" disallow="pedestrian" speed="13.89" length="97.56" width="3.50" shape="68.25,315.56 68.25,218.00"/>
    </edge>
    <edge id="q1.q3.se" from="q1.q3" to="q1.se" priority="1" shape="460.00,56.00 459.73,58.73 458.93,61.36 457.64,63.78 455.90,65.90 453.78,67.64 451.36,68.93 448.73,69.73 446.00,70.00">
        <lane id="q1.q3.se_0" index="0" allow="pedestrian" speed="7.59" length="9.32" width="2.00" shape="462.25,64.69 461.40,66.29 459.10,69.10 456.29,71.40 454.69,72.25"/>
        <lane id="q1.q3.se_1" index="1" disallow="pedestrian" speed="7.59" length="9.32" width="3.50" shape="459.47,64.06 459.10,64.76 457.14,67.14 454.76,69.10 454.06,69.47"/>
    </edge>
    <edge id="q1.se.q3" from="q1.se" to="q1.q3" priority="2" shape="446.00,70.00 448.73,69.73 451.36,68.93 453.78,67.64 455.90,65.90 457.64,63.78 458.93,61.36 459.73,58.73 460.00,56.00">
        <lane id="q1.se.q3_0" index="0" allow="pedestrian" speed="6.20" length="1.37" width="2.00" shape="450.91,60.23 450.97,60.04"/>
        <lane id="q1.se.q3_1" index="1" disallow="pedestrian" speed="6.20" length="1.37" width="3.50" shape="452.12,62.23 452.24,62.08"/>
        <lane id="q1.se.q3_2" index="2" disallow="pedestrian" speed="6.20" length="1.37" width="3.50" shape="453.23,65.83 454.66,64.66 455.83,63.23"/>
    </edge>
    <edge id="q1_q3" from="q1.q3" to="q3.q1" priority="1">
        <lane id="q1_q3_0" index="0" allow="pedestrian" speed="11.11" length="92.89" width="2.00" shape="455.50,47.16 455.50,-45.73"/>
        <lane id="q1_q3_1" index="1" disallow="pedestrian" speed="11.11" length="92.89" width="3.50" shape="458.25,47.16 458.25,-45.73"/>
    </edge>
    <edge id="q1_se" from="q1.se" to="se" priority="2">
        <lane id="q1_se_0" index="0" allow="pedestrian" speed="13.89" length="89.16" width="2.00" shape="437.16,78.00 348.00,78.00"/>
        <lane id="q1_se_1" index="1" disallow="pedestrian" speed="13.89" length="89.16" width="3.50" shape="437.16,75.25 348.00,75.25"/>
        <lane id="q1_se_2" index="2" disallow="pedestrian" speed="13.89" length="89.16" width="3.50" shape="437.16,71.75 348.00,71.75"/>
    </edge>
    <edge id="q2.q3.se" from="q2.q3" to="q2.se" priority="1" shape="344.00,-60.00 341.27,-59.73 338.64,-58.93 336.22,-57.64 334.10,-55.90 332.36,-53.78 331.07,-51.36 330.27,-48.73 330.00,-46.00">
        <lane id="q2.q3.se_0" index="0" allow="pedestrian" speed="7.59" length="1.37" width="2.00" shape="337.33,-52.74 337.20,-52.59"/>
        <lane id="q2.q3.se_1" index="1" disallow="pedestrian" speed="7.59" length="1.37" width="3.50" shape="336.33,-55.46 335.34,-54.66 334.54,-53.67"/>
    </edge>
    <edge id="q2.se.q3" from="q2.se" to="q2.q3" priority="2" shape="330.00,-46.00 330.27,-48.73 331.07,-51.36 332.36,-53.78 334.10,-55.90 336.22,-57.64 338.64,-58.93 341.27,-59.73 344.00,-60.00">
        <lane id="q2.se.q3_0" index="0" allow="pedestrian" speed="6.20" length="11.60" width="2.00" shape="324.05,-55.20 325.67,-58.24 328.42,-61.58 331.76,-64.33 334.80,-65.95"/>
        <lane id="q2.se.q3_1" index="1" disallow="pedestrian" speed="6.20" length="11.60" width="3.50" shape="326.94,-54.78 327.97,-56.71 330.37,-59.63 333.29,-62.03 335.22,-63.06"/>
        <lane id="q2.se.q3_2" index="2" disallow="pedestrian" speed="6.20" length="11.60" width="3.50" shape="330.62,-54.24 330.90,-54.76 332.86,-57.14 335.24,-59.10 335.76,-59.38"/>
    </edge>
    <edge id="q2_q3" from="q2.q3" to="q3.q2" priority="1">
        <lane id="q2_q3_0" index="0" allow="pedestrian" speed="11.11" length="93.06" width="2.00" shape="352.67,-64.50 445.73,-64.50"/>
        <lane id="q2_q3_1" index="1" disallow="pedestrian" speed="11.11" length="93.06" width="3.50" shape="352.67,-61.75 445.73,-61.75"/>
    </edge>
    <edge id="q2_se" from="q2.se" to="se" priority="2">
        <lane id="q2_se_0" index="0" allow="pedestrian" speed="13.89" length="89.33" width="2.00" shape="338.00,-37.33 338.00,52.00"/>
        <lane id="q2_se_1" index="1" disallow="pedestrian" speed="13.89" length="89.33" width="3.50" shape="335.25,-37.33 335.25,52.00"/>
        <lane id="q2_se_2" index="2" disallow="pedestrian" speed="13.89" length="89.33" width="3.50" shape="331.75,-37.33 331.75,52.00"/>
    </edge>
    <edge id="q3.q1.q2" from="q3.q1" to="q3.q2" priority="1" shape="460.00,-46.00 459.73,-48.73 458.93,-51.36 457.64,-53.78 455.90,-55.90 453.78,-57.64 451.36,-58.93 448.73,-59.73 446.00,-60.00">
        <lane id="q3.q1.q2_0" index="0" allow="pedestrian" speed="7.59" length="17.11" width="2.00" shape="455.50,-45.83 455.30,-47.85 454.75,-49.63 453.88,-51.27 452.70,-52.70 451.27,-53.88 449.63,-54.75 447.85,-55.30 445.83,-55.50"/>
        <lane id="q3.q1.q2_1" index="1" disallow="pedestrian" speed="7.59" length="17.11" width="3.50" shape="458.23,-46.10 458.01,-48.39 457.31,-50.69 456.18,-52.80 454.66,-54.66 452.80,-56.18 450.69,-57.31 448.39,-58.01 446.10,-58.23"/>
    </edge>
    <edge id="q3.q2.q1" from="q3.q2" to="q3.q1" priority="1" shape="446.00,-60.00 448.73,-59.73 451.36,-58.93 453.78,-57.64 455.90,-55.90 457.64,-53.78 458.93,-51.36 459.73,-48.73 460.00,-46.00">
        <lane id="q3.q2.q1_0" index="0" allow="pedestrian" speed="7.59" length="25.72" width="2.00" shape="446.71,-64.45 449.61,-64.16 453.09,-63.11 456.29,-61.40 459.10,-59.10 461.40,-56.29 463.11,-53.09 464.16,-49.61 464.45,-46.71"/>
        <lane id="q3.q2.q1_1" index="1" disallow="pedestrian" speed="7.59" length="25.72" width="3.50" shape="446.44,-61.71 449.07,-61.45 452.03,-60.55 454.76,-59.10 457.14,-57.14 459.10,-54.76 460.55,-52.03 461.45,-49.07 461.71,-46.44"/>
    </edge>
    <edge id="q3_q1" from="q3.q1" to="q1.q3" priority="1">
        <lane id="q3_q1_0" index="0" allow="pedestrian" speed="11.11" length="92.89" width="2.00" shape="464.50,-45.73 464.50,47.16"/>
        <lane id="q3_q1_1" index="1" disallow="pedestrian" speed="11.11" length="92.89" width="3.50" shape="461.75,-45.73 461.75,47.16"/>
    </edge>
    <edge id="q3_q2" from="q3.q2" to="q2.q3" priority="1">
        <lane id="q3_q2_0" index="0" allow="pedestrian" speed="11.11" length="93.06" width="2.00" shape="445.73,-55.50 352.67,-55.50"/>
        <lane id="q3_q2_1" index="1" disallow="pedestrian" speed="11.11" length="93.06" width="3.50" shape="445.73,-58.25 352.67,-58.25"/>
    </edge>
    <edge id="rE_e1" from="rE" to="e1" priority="3">
        <lane id="rE_e1_0" index="0" allow="pedestrian" speed="13.89" length="65.16" width="2.00" shape="246.84,192.00 312.00,192.00"/>
        <lane id="rE_e1_1" index="1" disallow="pedestrian" speed="13.89" length="65.16" width="3.50" shape="246.84,194.75 312.00,194.75"/>
        <lane id="rE_e1_2" index="2" disallow="pedestrian" speed="13.89" length="65.16" width="3.50" shape="246.84,198.25 312.00,198.25"/>
    </edge>
    <edge id="rE_rN" from="rE" to="rN" priority="3" shape="230.00,200.00 229.54,205.21 228.19,210.26 225.98,215.00 222.98,219.28 219.28,222.98 215.00,225.98 210.26,228.19 205.21,229.54 200.00,230.00">
        <lane id="rE_rN_0" index="0" allow="pedestrian" speed="8.33" length="19.50" width="2.00" shape="233.73,217.31 232.93,219.02 229.13,224.44 224.44,229.13 219.02,232.93 217.31,233.73"/>
        <lane id="rE_rN_1" index="1" disallow="pedestrian" speed="8.33" length="19.50" width="3.50" shape="230.85,216.98 230.54,217.64 227.02,222.67 222.67,227.02 217.64,230.54 216.98,230.85"/>
        <lane id="rE_rN_2" index="2" disallow="pedestrian" speed="8.33" length="19.50" width="3.50" shape="227.03,216.55 224.33,220.41 220.41,224.33 216.55,227.03"/>
    </edge>
    <edge id="rN_n1" from="rN" to="n1" priority="3">
        <lane id="rN_n1_0" index="0" allow="pedestrian" speed="13.89" length="65.16" width="2.00" shape="208.00,246.84 208.00,312.00"/>
        <lane id="rN_n1_1" index="1" disallow="pedestrian" speed="13.89" length="65.16" width="3.50" shape="205.25,246.84 205.25,312.00"/>
        <lane id="rN_n1_2" index="2" disallow="pedestrian" speed="13.89" length="65.16" width="3.50" shape="201.75,246.84 201.75,312.00"/>
    </edge>
    <edge id="rN_rW" from="rN" to="rW" priority="3" shape="200.00,230.00 194.79,229.54 189.74,228.19 185.00,225.98 180.72,222.98 177.02,219.28 174.02,215.00 171.81,210.26 170.46,205.21 170.00,200.00">
        <lane id="rN_rW_0" index="0" allow="pedestrian" speed="8.33" length="19.50" width="2.00" shape="182.69,233.73 180.98,232.93 175.56,229.13 170.87,224.44 167.07,219.02 166.27,217.31"/>
        <lane id="rN_rW_1" index="1" disallow="pedestrian" speed="8.33" length="19.50" width="3.50" shape="183.02,230.85 182.36,230.54 177.33,227.02 172.98,222.67 169.46,217.64 169.15,216.98"/>
        <lane id="rN_rW_2" index="2" disallow="pedestrian" speed="8.33" length="19.50" width="3.50" shape="183.45,227.03 179.59,224.33 175.67,220.41 172.97,216.55"/>
    </edge>
    <edge id="rS_rE" from="rS" to="rE" priority="3" shape="200.00,170.00 205.21,170.46 210.26,171.81 215.00,174.02 219.28,177.02 222.98,180.72 225.98,185.00 228.19,189.74 229.54,194.79 230.00,200.00">
        <lane id="rS_rE_0" index="0" allow="pedestrian" speed="8.33" length="19.50" width="2.00" shape="217.31,166.27 219.02,167.07 224.44,170.87 229.13,175.56 232.93,180.98 233.73,182.69"/>
        <lane id="rS_rE_1" index="1" disallow="pedestrian" speed="8.33" length="19.50" width="3.50" shape="216.98,169.15 217.64,169.46 222.67,172.98 227.02,177.33 230.54,182.36 230.85,183.02"/>
        <lane id="rS_rE_2" index="2" disallow="pedestrian" speed="8.33" length="19.50" width="3.50" shape="216.55,172.97 220.41,175.67 224.33,179.59 227.03,183.45"/>
    </edge>
    <edge id="rS_s1" from="rS" to="s1" priority="3">
        <lane id="rS_s1_0" index="0" allow="pedestrian" speed="13.89" length="65.16" width="2.00" shape="192.00,153.16 192.00,88.00"/>
        <lane id="rS_s1_1" index="1" disallow="pedestrian" speed="13.89" length="65.16" width="3.50" shape="194.75,153.16 194.75,88.00"/>
        <lane id="rS_s1_2" index="2" disallow="pedestrian" speed="13.89" length="65.16" width="3.50" shape="198.25,153.16 198.25,88.00"/>
    </edge>
    <edge id="rW_m1" from="rW" to="m1" priority="3">
        <lane id="rW_m1_0" index="0" allow="pedestrian" speed="13.89" length="9.74" width="2.00" shape="153.16,208.00 143.42,208.00"/>
        <lane id="rW_m1_1" index="1" disallow="pedestrian" speed="13.89" length="9.74" width="3.50" shape="153.16,205.25 143.42,205.25"/>
        <lane id="rW_m1_2" index="2" disallow="pedestrian" speed="13.89" length="9.74" width="3.50" shape="153.16,201.75 143.42,201.75"/>
    </edge>
    <edge id="rW_rS" from="rW" to="rS" priority="3" shape="170.00,200.00 170.46,194.79 171.81,189.74 174.02,185.00 177.02,180.72 180.72,177.02 185.00,174.02 189.74,171.81 194.79,170.46 200.00,170.00">
        <lane id="rW_rS_0" index="0" allow="pedestrian" speed="8.33" length="19.50" width="2.00" shape="166.27,182.69 167.07,180.98 170.87,175.56 175.56,170.87 180.98,167.07 182.69,166.27"/>
        <lane id="rW_rS_1" index="1" disallow="pedestrian" speed="8.33" length="19.50" width="3.50" shape="169.15,183.02 169.46,182.36 172.98,177.33 177.33,172.98 182.36,169.46 183.02,169.15"/>
        <lane id="rW_rS_2" index="2" disallow="pedestrian" speed="8.33" length="19.50" width="3.50" shape="172.97,183.45 175.67,179.59 179.59,175.67 183.45,172.97"/>
    </edge>
    <edge id="s1_rS" from="s1" to="rS" priority="3">
        <lane id="s1_rS_0" index="0" allow="pedestrian" speed="13.89" length="65.16" width="2.00" shape="208.00,88.00 208.00,153.16"/>
        <lane id="s1_rS_1" index="1" disallow="pedestrian" speed="13.89" length="65.16" width="3.50" shape="205.25,88.00 205.25,153.16"/>
        <lane id="s1_rS_2" index="2" disallow="pedestrian" speed="13.89" length="65.16" width="3.50" shape="201.75,88.00 201.75,153.16"/>
    </edge>
    <edge id="s1_se" from="s1" to="se" priority="2">
        <lane id="s1_se_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="218.00,62.00 312.00,62.00"/>
        <lane id="s1_se_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="218.00,64.75 312.00,64.75"/>
        <lane id="s1_se_2" index="2" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="218.00,68.25 312.00,68.25"/>
    </edge>
    <edge id="s1_sw" from="s1" to="sw" priority="2">
        <lane id="s1_sw_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="182.00,78.00 88.00,78.00"/>
        <lane id="s1_sw_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="182.00,75.25 88.00,75.25"/>
        <lane id="s1_sw_2" index="2" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="182.00,71.75 88.00,71.75"/>
    </edge>
    <edge id="se_e1" from="se" to="e1" priority="2">
        <lane id="se_e1_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="338.00,88.00 338.00,182.00"/>
        <lane id="se_e1_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="335.25,88.00 335.25,182.00"/>
        <lane id="se_e1_2" index="2" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="331.75,88.00 331.75,182.00"/>
    </edge>
    <edge id="se_q1" from="se" to="q1.se" priority="2">
        <lane id="se_q1_0" index="0" allow="pedestrian" speed="13.89" length="89.16" width="2.00" shape="348.00,62.00 437.16,62.00"/>
        <lane id="se_q1_1" index="1" disallow="pedestrian" speed="13.89" length="89.16" width="3.50" shape="348.00,64.75 437.16,64.75"/>
        <lane id="se_q1_2" index="2" disallow="pedestrian" speed="13.89" length="89.16" width="3.50" shape="348.00,68.25 437.16,68.25"/>
    </edge>
    <edge id="se_q2" from="se" to="q2.se" priority="2">
        <lane id="se_q2_0" index="0" allow="pedestrian" speed="13.89" length="89.33" width="2.00" shape="322.00,52.00 322.00,-37.33"/>
        <lane id="se_q2_1" index="1" disallow="pedestrian" speed="13.89" length="89.33" width="3.50" shape="324.75,52.00 324.75,-37.33"/>
        <lane id="se_q2_2" index="2" disallow="pedestrian" speed="13.89" length="89.33" width="3.50" shape="328.25,52.00 328.25,-37.33"/>
    </edge>
    <edge id="se_s1" from="se" to="s1" priority="2">
        <lane id="se_s1_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="312.00,78.00 218.00,78.00"/>
        <lane id="se_s1_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="312.00,75.25 218.00,75.25"/>
        <lane id="se_s1_2" index="2" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="312.00,71.75 218.00,71.75"/>
    </edge>
    <edge id="sw_s1" from="sw" to="s1" priority="2">
        <lane id="sw_s1_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="88.00,62.00 182.00,62.00"/>
        <lane id="sw_s1_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="88.00,64.75 182.00,64.75"/>
        <lane id="sw_s1_2" index="2" disallow="pedestrian" speed="13.89" length="94.00" width="3.50" shape="88.00,68.25 182.00,68.25"/>
    </edge>
    <edge id="sw_t0" from="sw" to="t0" priority="1">
        <lane id="sw_t0_0" index="0" allow="pedestrian" speed="11.11" length="81.48" width="2.00" shape="52.62,84.61 -18.91,123.62"/>
        <lane id="sw_t0_1" index="1" disallow="pedestrian" speed="11.11" length="81.48" width="3.50" shape="51.30,82.19 -20.23,121.21"/>
    </edge>
    <edge id="sw_w1" from="sw" to="w1" priority="2">
        <lane id="sw_w1_0" index="0" allow="pedestrian" speed="13.89" length="91.83" width="2.00" shape="78.00,90.17 78.00,182.00"/>
        <lane id="sw_w1_1" index="1" disallow="pedestrian" speed="13.89" length="91.83" width="3.50" shape="75.25,90.17 75.25,182.00"/>
        <lane id="sw_w1_2" index="2" disallow="pedestrian" speed="13.89" length="91.83" width="3.50" shape="71.75,90.17 71.75,182.00"/>
    </edge>
    <edge id="t0_m1" from="t0" to="m1" priority="1" shape="-40.00,130.00 10.00,130.00,-6.00 110.00,130.00,-6.00 125.00,160.00 130.00,200.00">
        <lane id="t0_m1_0" index="0" allow="pedestrian" speed="11.11" length="189.16" width="2.00" shape="-18.43,125.50,-2.59 10.00,125.50,-6.00 112.78,125.50,-6.00 129.37,158.68 132.14,180.83"/>
        <lane id="t0_m1_1" index="1" disallow="pedestrian" speed="11.11" length="189.16" width="3.50" shape="-18.43,128.25,-2.59 10.00,128.25,-6.00 111.08,128.25,-6.00 126.70,159.49 129.41,181.17"/>
    </edge>
    <edge id="t0_sw" from="t0" to="sw" priority="1">
        <lane id="t0_sw_0" index="0" allow="pedestrian" speed="11.11" length="81.48" width="2.00" shape="-23.22,115.72 48.31,76.70"/>
        <lane id="t0_sw_1" index="1" disallow="pedestrian" speed="11.11" length="81.48" width="3.50" shape="-21.90,118.14 49.63,79.12"/>
    </edge>
    <edge id="w1_m1" from="w1" to="m1" priority="3">
        <lane id="w1_m1_0" index="0" allow="pedestrian" speed="13.89" length="26.33" width="2.00" shape="88.00,192.00 114.33,192.00"/>
        <lane id="w1_m1_1" index="1" disallow="pedestrian" speed="13.89" length="26.33" width="3.50" shape="88.00,194.75 114.33,194.75"/>
        <lane id="w1_m1_2" index="2" disallow="pedestrian" speed="13.89" length="26.33" width="3.50" shape="88.00,198.25 114.33,198.25"/>
    </edge>
    <edge id="w1_nw" from="w1" to="nw.w1" priority="2">
        <lane id="w1_nw_0" index="0" allow="pedestrian" speed="13.89" length="97.56" width="2.00" shape="78.00,218.00 78.00,315.56"/>
        <lane id="w1_nw_1" index="1" disallow="pedestrian" speed="13.89" length="97.56" width="3.50" shape="75.25,218.00 75.25,315.56"/>
        <lane id="w1_nw_2" index="2" disallow="pedestrian" speed="13.89" length="97.56" width="3.50" shape="71.75,218.00 71.75,315.56"/>
    </edge>
    <edge id="w1_sw" from="w1" to="sw" priority="2">
        <lane id="w1_sw_0" index="0" allow="pedestrian" speed="13.89" length="91.83" width="2.00" shape="62.00,182.00 62.00,90.17"/>
        <lane id="w1_sw_1" index="1" disallow="pedestrian" speed="13.89" length="91.83" width="3.50" shape="64.75,182.00 64.75,90.17"/>
        <lane id="w1_sw_2" index="2" disallow="pedestrian" speed="13.89" length="91.83" width="3.50" shape="68.25,182.00 68.25,90.17"/>
    </edge>
    <edge id="x1.d1.five" from="x1.d1" to="x1.five" priority="1" shape="458.74,345.16 458.68,342.27 458.03,339.46 456.81,336.84 455.09,334.52 452.92,332.61 450.41,331.18 447.66,330.30 444.78,330.00">
        <lane id="x1.d1.five_0" index="0" allow="pedestrian" speed="7.59" length="18.01" width="2.00" shape="454.24,344.97 454.19,342.83 453.75,340.93 452.92,339.15 451.76,337.58 450.29,336.29 448.59,335.32 446.73,334.73 444.60,334.51"/>
        <lane id="x1.d1.five_1" index="1" disallow="pedestrian" speed="7.59" length="18.01" width="3.50" shape="456.98,344.91 456.93,342.49 456.37,340.03 455.30,337.74 453.79,335.71 451.90,334.04 449.70,332.79 447.30,332.02 444.88,331.77"/>
    </edge>
    <edge id="x1.five.d1" from="x1.five" to="x1.d1" priority="1" shape="444.78,330.00 447.66,330.30 450.41,331.18 452.92,332.61 455.09,334.52 456.81,336.84 458.03,339.46 458.68,342.27 458.74,345.16">
        <lane id="x1.five.d1_0" index="0" allow="pedestrian" speed="7.59" length="27.08" width="2.00" shape="445.53,325.55 448.59,325.87 452.23,327.04 455.55,328.93 458.42,331.46 460.70,334.53 462.31,337.99 463.17,341.71 463.23,344.78"/>
        <lane id="x1.five.d1_1" index="1" disallow="pedestrian" speed="7.59" length="27.08" width="3.50" shape="445.25,328.29 448.02,328.58 451.12,329.57 453.94,331.18 456.39,333.33 458.32,335.94 459.69,338.89 460.43,342.05 460.48,344.84"/>
    </edge>
    <edge id="x1_d1" from="x1.d1" to="d1" priority="1">
        <lane id="x1_d1_0" index="0" allow="pedestrian" speed="11.11" length="84.06" width="2.00" shape="463.20,345.82 456.22,429.59"/>
        <lane id="x1_d1_1" index="1" disallow="pedestrian" speed="11.11" length="84.06" width="3.50" shape="460.46,345.59 453.48,429.36"/>
    </edge>
    <edge id="x1_five" from="x1.five" to="five" priority="1">
        <lane id="x1_five_0" index="0" allow="pedestrian" speed="11.11" length="92.22" width="2.00" shape="444.49,334.50 352.28,334.50"/>
        <lane id="x1_five_1" index="1" disallow="pedestrian" speed="11.11" length="92.22" width="3.50" shape="444.49,331.75 352.28,331.75"/>
    </edge>
    <edge id="y1.d1.five" from="y1.d1" to="y1.five" priority="1" shape="345.16,458.74 342.27,458.68 339.46,458.03 336.84,456.81 334.52,455.09 332.61,452.92 331.18,450.41 330.30,447.66 330.00,444.78">
        <lane id="y1.d1.five_0" index="0" allow="pedestrian" speed="7.59" length="27.08" width="2.00" shape="344.78,463.23 341.71,463.17 337.99,462.31 334.53,460.70 331.46,458.42 328.93,455.55 327.04,452.23 325.87,448.59 325.55,445.53"/>
        <lane id="y1.d1.five_1" index="1" disallow="pedestrian" speed="7.59" length="27.08" width="3.50" shape="344.84,460.48 342.05,460.43 338.89,459.69 335.94,458.32 333.33,456.39 331.18,453.94 329.57,451.12 328.58,448.02 328.29,445.25"/>
    </edge>
    <edge id="y1.five.d1" from="y1.five" to="y1.d1" priority="1" shape="330.00,444.78 330.30,447.66 331.18,450.41 332.61,452.92 334.52,455.09 336.84,456.81 339.46,458.03 342.27,458.68 345.16,458.74">
        <lane id="y1.five.d1_0" index="0" allow="pedestrian" speed="7.59" length="18.01" width="2.00" shape="334.51,444.60 334.73,446.73 335.32,448.59 336.29,450.29 337.58,451.76 339.15,452.92 340.93,453.75 342.83,454.19 344.97,454.24"/>
        <lane id="y1.five.d1_1" index="1" disallow="pedestrian" speed="7.59" length="18.01" width="3.50" shape="331.77,444.88 332.02,447.30 332.79,449.70 334.04,451.90 335.71,453.79 337.74,455.30 340.03,456.37 342.49,456.93 344.91,456.98"/>
    </edge>
    <edge id="y1_d1" from="y1.d1" to="d1" priority="1">
        <lane id="y1_d1_0" index="0" allow="pedestrian" speed="11.11" length="84.06" width="2.00" shape="345.07,454.23 428.84,447.25"/>
        <lane id="y1_d1_1" index="1" disallow="pedestrian" speed="11.11" length="84.06" width="3.50" shape="345.30,456.97 429.07,449.99"/>
    </edge>
    <edge id="y1_five" from="y1.five" to="five" priority="1">
        <lane id="y1_five_0" index="0" allow="pedestrian" speed="11.11" length="92.22" width="2.00" shape="325.50,444.49 325.50,352.28"/>
        <lane id="y1_five_1" index="1" disallow="pedestrian" speed="11.11" length="92.22" width="3.50" shape="328.25,444.49 328.25,352.28"/>
    </edge>

    <tlLogic id="e1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGGGgrrrrrG"/>
        <phase duration="5"  state="gGGGGgrrrrrr"/>
        <phase duration="3"  state="yyyyyyrrrrrr"/>
        <phase duration="37" state="rrrrrrgggGGr"/>
        <phase duration="5"  state="rrrrrrgggrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="five" type="static" programID="0" offset="0">
        <phase duration="11" state="gGGggrrrrrrrrrGGGgrrrrrrrrG"/>
        <phase duration="5"  state="gGGggrrrrrrrrrGGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyggrrrrrrrrryyygrrrrrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrrrrrGrrrrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrrrrrryrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="12" state="rrrrrrrrrGGGGgrrrrgGggrrrGr"/>
        <phase duration="5"  state="rrrrrrrrrGGGGgrrrrgGggrrrrr"/>
        <phase duration="3"  state="rrrrrrrrryyyygrrrryyggrrrrr"/>
        <phase duration="6"  state="rrrrrrrrrrrrrGrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrryrrrrrryyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="12" state="rrrrrgGGgrrrrrrrrrrrrrGrGrr"/>
        <phase duration="5"  state="rrrrrgGGgrrrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyrrrrrrrrrrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrGGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="se" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="w1" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrrgGGrGr"/>
        <phase duration="5"  state="GGgrrrgGGrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="37" state="rrrgggrrrGrG"/>
        <phase duration="5"  state="rrrgggrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
    </tlLogic>

    <junction id="d1" type="priority" x="450.00" y="450.00" incLanes="x1_d1_0 x1_d1_1 five_d1_0 five_d1_1 y1_d1_0 y1_d1_1 :d1_w1_0 :d1_w2_0 :d1_w0_0" intLanes=":d1_0_0 :d1_6_0 :d1_2_0 :d1_3_0 :d1_7_0 :d1_8_0 :d1_c0_0 :d1_c1_0 :d1_c2_0" shape="457.21,429.67 446.25,428.76 445.85,431.32 445.13,433.03 444.10,433.89 442.76,433.90 441.11,433.06 439.14,431.36 431.36,439.14 433.06,441.11 433.90,442.76 433.89,444.10 433.03,445.13 431.32,445.85 428.76,446.25 429.67,457.21 437.50,455.86 444.03,453.21 449.27,449.27 453.21,444.03 455.86,437.50" radius="9.00">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="1"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="e1" type="traffic_light" x="330.00" y="200.00" incLanes="five_e1_0 five_e1_1 five_e1_2 se_e1_0 se_e1_1 se_e1_2 rE_e1_0 rE_e1_1 rE_e1_2 :e1_w1_0 :e1_w2_0 :e1_w0_0" intLanes=":e1_9_0 :e1_1_0 :e1_1_1 :e1_3_0 :e1_3_1 :e1_10_0 :e1_11_0 :e1_11_1 :e1_12_0 :e1_c0_0 :e1_c1_0 :e1_c2_0" shape="321.00,218.00 339.00,218.00 339.00,182.00 321.00,182.00 320.75,184.75 320.00,187.00 318.75,188.75 317.00,190.00 314.75,190.75 312.00,191.00 312.00,209.00 314.75,209.25 317.00,210.00 318.75,211.25 320.00,213.00 320.75,215.25" radius="9.00">
        <request index="0"  response="101000000000" foes="101000000000" cont="1"/>
        <request index="1"  response="011111000000" foes="011111100000" cont="0"/>
        <request index="2"  response="011110000000" foes="011111100000" cont="0"/>
        <request index="3"  response="011000000000" foes="011100000000" cont="0"/>
        <request index="4"  response="011100000000" foes="011100000000" cont="0"/>
        <request index="5"  response="110100000110" foes="110100000110" cont="1"/>
        <request index="6"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="7"  response="110000000110" foes="110000000110" cont="1"/>
        <request index="8"  response="101000111110" foes="101000111110" cont="1"/>
        <request index="9"  response="000000000000" foes="000100011111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111110" cont="0"/>
        <request index="11" response="000000000000" foes="000111100001" cont="0"/>
    </junction>
    <junction id="five" type="traffic_light" x="330.00" y="330.00" incLanes="y1_five_0 y1_five_1 d1_five_0 d1_five_1 x1_five_0 x1_five_1 e1_five_0 e1_five_1 e1_five_2 n1_five_0 n1_five_1 n1_five_2 :five_w1_0 :five_w2_0 :five_w3_0 :five_w4_0 :five_w0_0" intLanes=":five_22_0 :five_1_0 :five_1_1 :five_23_0 :five_24_0 :five_25_0 :five_26_0 :five_27_0 :five_28_0 :five_29_0 :five_30_0 :five_11_0 :five_11_1 :five_31_0 :five_32_0 :five_33_0 :five_16_0 :five_34_0 :five_35_0 :five_19_0 :five_36_0 :five_37_0 :five_c0_0 :five_c1_0 :five_c2_0 :five_c3_0 :five_c4_0" shape="324.50,352.28 335.50,352.28 335.68,349.70 336.21,347.99 337.09,347.12 338.33,347.11 339.92,347.95 341.86,349.64 349.64,341.86 347.95,339.92 347.11,338.33 347.12,337.09 347.99,336.21 349.70,335.68 352.28,335.50 352.28,324.50 348.22,324.15 344.90,323.11 342.32,321.38 340.48,318.94 339.37,315.82 339.00,312.00 321.00,312.00 320.75,314.75 320.00,317.00 318.75,318.75 317.00,320.00 314.75,320.75 312.00,321.00 312.00,339.00 315.82,339.37 318.94,340.48 321.38,342.32 323.11,344.90 324.15,348.22" radius="9.00">
        <request index="0"  response="100010000000000000001000000" foes="100010000000001100001000000" cont="1"/>
        <request index="1"  response="010011101000000000001000000" foes="010011111100011100011000000" cont="0"/>
        <request index="2"  response="010011100000010000011000000" foes="010011111100011100011000000" cont="0"/>
        <request index="3"  response="001011100011110000111000000" foes="001011110011111100111000000" cont="1"/>
        <request index="4"  response="000111100011000011111000000" foes="000111100011000011111000000" cont="1"/>
        <request index="5"  response="000111000010000010000000000" foes="000111000010000010000000000" cont="1"/>
        <request index="6"  response="100101000010001110000011111" foes="100101000010001110000011111" cont="1"/>
        <request index="7"  response="010100110110011110000011110" foes="010100110110011110000011110" cont="1"/>
        <request index="8"  response="001100110001111110000011000" foes="001100110001111110000011000" cont="1"/>
        <request index="9"  response="001100000001000000000010000" foes="001100100001000000000010000" cont="1"/>
        <request index="10" response="001010000011000000111110000" foes="001011100011000000111110000" cont="1"/>
        <request index="11" response="101000000111000000111001111" foes="101001100111000000111001111" cont="0"/>
        <request index="12" response="101000000111000000110001111" foes="101001100111000000111001111" cont="0"/>
        <request index="13" response="011000010111000000110001110" foes="011000010111000000110001110" cont="1"/>
        <request index="14" response="011000000000000000100000000" foes="011000010000000000100001000" cont="1"/>
        <request index="15" response="010100100000010011100000000" foes="010100110000011111100011000" cont="1"/>
        <request index="16" response="010011100000010010011100000" foes="010011110000011110011111000" cont="0"/>
        <request index="17" response="110001100000010000010000110" foes="110001110000011100010000110" cont="1"/>
        <request index="18" response="110000000000000000000000110" foes="110000000000000000000000110" cont="1"/>
        <request index="19" response="101000000111100000110001110" foes="101000000111110000110001110" cont="0"/>
        <request index="20" response="100100000111001111110011110" foes="100100000111001111110011110" cont="1"/>
        <request index="21" response="100010000110001110001111110" foes="100010000110001110001111110" cont="1"/>
        <request index="22" response="000000000000000000000000000" foes="000001000010000010000111111" cont="0"/>
        <request index="23" response="000000000000000000000000000" foes="000000100001000001111110000" cont="0"/>
        <request index="24" response="000000000000000000000000000" foes="000000010000111111100001000" cont="0"/>
        <request index="25" response="000000000000000000000000000" foes="000000001111110000010000110" cont="0"/>
        <request index="26" response="000000000000000000000000000" foes="000001111100001100001000001" cont="0"/>
    </junction>
    <junction id="m1" type="priority" x="130.00" y="200.00" incLanes="rW_m1_0 rW_m1_1 rW_m1_2 t0_m1_0 t0_m1_1 w1_m1_0 w1_m1_1 w1_m1_2 :m1_w1_0 :m1_w2_0 :m1_w0_0" intLanes=":m1_0_0 :m1_0_1 :m1_8_0 :m1_3_0 :m1_4_0 :m1_9_0 :m1_6_0 :m1_6_1 :m1_c0_0 :m1_c1_0 :m1_c2_0" shape="143.42,209.00 143.42,191.00 140.63,190.71 138.27,189.86 136.35,188.43 134.85,186.42 133.77,183.85 133.13,180.71 122.22,182.07 122.31,184.80 121.84,187.03 120.80,188.77 119.21,190.01 117.05,190.75 114.33,191.00 114.33,209.00" radius="9.00">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011100000" foes="01111110000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000100" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="n1" type="priority" x="200.00" y="330.00" incLanes="five_n1_0 five_n1_1 five_n1_2 rN_n1_0 rN_n1_1 rN_n1_2 nw_n1_0 nw_n1_1 nw_n1_2 :n1_w1_0 :n1_w2_0 :n1_w0_0" intLanes=":n1_0_0 :n1_0_1 :n1_2_0 :n1_10_0 :n1_10_1 :n1_5_0 :n1_6_0 :n1_6_1 :n1_8_0 :n1_8_1 :n1_c0_0 :n1_c1_0 :n1_c2_0" shape="218.00,339.00 218.00,321.00 215.25,320.75 213.00,320.00 211.25,318.75 210.00,317.00 209.25,314.75 209.00,312.00 191.00,312.00 190.75,314.75 190.00,317.00 188.75,318.75 187.00,320.00 184.75,320.75 182.00,321.00 182.00,339.00" radius="9.00">
        <request index="0"  response="0000000100000" foes="1010000100000" cont="0"/>
        <request index="1"  response="0000000100000" foes="1010000100000" cont="0"/>
        <request index="2"  response="0101111100000" foes="0111111100000" cont="0"/>
        <request index="3"  response="0010000000000" foes="0111100000000" cont="1"/>
        <request index="4"  response="0010000000000" foes="0111100000000" cont="1"/>
        <request index="5"  response="1000000000000" foes="1101100000111" cont="0"/>
        <request index="6"  response="0100000000000" foes="1100000000100" cont="0"/>
        <request index="7"  response="0100000000000" foes="1100000000100" cont="0"/>
        <request index="8"  response="0000000111000" foes="1010000111100" cont="0"/>
        <request index="9"  response="0000000111000" foes="1010000111100" cont="0"/>
        <request index="10" response="0001100000111" foes="0001100011111" cont="0"/>
        <request index="11" response="0000000111000" foes="0000011111100" cont="0"/>
        <request index="12" response="0001111000011" foes="0001111100011" cont="0"/>
    </junction>
    <junction id="nw.n1" type="priority" x="84.00" y="330.00" incLanes="n1_nw_0 n1_nw_1 n1_nw_2 nw.w1.n1_0 nw.w1.n1_1 nw.w1.n1_2 :nw.n1_w1_0" intLanes=":nw.n1_0_0 :nw.n1_0_1 :nw.n1_2_0 :nw.n1_2_1 :nw.n1_c0_0" shape="84.44,339.00 84.44,321.00 82.67,338.91 83.33,338.97 83.56,338.99 83.79,339.00 84.07,339.00" radius="9.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="nw.w1" type="priority" x="70.00" y="316.00" incLanes="nw.n1.w1_0 nw.n1.w1_1 nw.n1.w1_2 w1_nw_0 w1_nw_1 w1_nw_2 :nw.w1_w1_0" intLanes=":nw.w1_0_0 :nw.w1_0_1 :nw.w1_2_0 :nw.w1_2_1 :nw.w1_c0_0" shape="61.09,317.33 79.00,315.56 61.00,315.56 61.00,316.21 61.01,316.44 61.03,316.67 61.05,316.95" radius="9.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="q1.q3" type="priority" x="460.00" y="56.00" incLanes="q3_q1_0 q3_q1_1 q1.se.q3_0 q1.se.q3_1 q1.se.q3_2 :q1.q3_w1_0" intLanes=":q1.q3_0_0 :q1.q3_1_0 :q1.q3_c0_0" shape="465.50,47.16 454.50,47.16 454.26,51.14 453.55,54.45 452.35,57.09 450.68,59.05 448.53,60.35 445.91,60.97 463.26,64.92 464.89,61.49 465.71,58.80 465.96,56.43 465.86,53.99 465.63,51.03" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="q1.se" type="priority" x="446.00" y="70.00" incLanes="q1.q3.se_0 q1.q3.se_1 se_q1_0 se_q1_1 se_q1_2 :q1.se_w1_0" intLanes=":q1.se_0_0 :q1.se_0_1 :q1.se_2_0 :q1.se_2_1 :q1.se_c0_0" shape="454.92,73.26 450.97,55.91 449.21,58.74 447.26,59.73 444.60,60.43 441.24,60.86 437.16,61.00 437.16,79.00 441.14,78.88 444.08,78.49 446.45,77.78 448.73,76.70 451.40,75.21" radius="9.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="q2.q3" type="priority" x="344.00" y="-60.00" incLanes="q3_q2_0 q3_q2_1 q2.se.q3_0 q2.se.q3_1 q2.se.q3_2 :q2.q3_w1_0" intLanes=":q2.q3_0_0 :q2.q3_1_0 :q2.q3_c0_0" shape="352.67,-54.50 352.67,-65.50 348.75,-65.91 345.75,-66.83 343.26,-67.84 340.85,-68.50 338.12,-68.36 334.64,-67.00 337.01,-50.78 339.60,-52.82 341.90,-53.55 344.84,-54.08 348.43,-54.39" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="q2.se" type="priority" x="330.00" y="-46.00" incLanes="se_q2_0 se_q2_1 se_q2_2 q2.q3.se_0 q2.q3.se_1 :q2.se_w1_0" intLanes=":q2.se_0_0 :q2.se_0_1 :q2.se_2_0 :q2.se_2_1 :q2.se_c0_0" shape="321.00,-37.33 339.00,-37.33 338.88,-41.74 338.81,-45.38 338.82,-48.98 338.96,-51.78 339.22,-52.99 323.00,-55.36 321.37,-51.87 320.59,-49.14 320.40,-46.74 320.57,-44.26 320.85,-41.26" radius="9.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="q3.q1" type="priority" x="460.00" y="-46.00" incLanes="q1_q3_0 q1_q3_1 q3.q2.q1_0 q3.q2.q1_1 :q3.q1_w1_0" intLanes=":q3.q1_0_0 :q3.q1_1_0 :q3.q1_c0_0" shape="454.50,-45.73 465.50,-45.73 465.50,-46.13 465.49,-46.27 465.48,-46.41 465.45,-46.81" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="q3.q2" type="priority" x="446.00" y="-60.00" incLanes="q3.q1.q2_0 q3.q1.q2_1 q2_q3_0 q2_q3_1 :q3.q2_w1_0" intLanes=":q3.q2_0_0 :q3.q2_1_0 :q3.q2_c0_0" shape="445.73,-54.50 446.81,-65.45 446.41,-65.48 446.27,-65.49 446.13,-65.50 445.73,-65.50" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="rE" type="priority" x="230.00" y="200.00" incLanes="e1_rE_0 e1_rE_1 e1_rE_2 rS_rE_0 rS_rE_1 rS_rE_2 :rE_w1_0" intLanes=":rE_0_0 :rE_0_1 :rE_6_0 :rE_6_1 :rE_4_0 :rE_4_1 :rE_c0_0" shape="246.84,209.00 246.84,191.00 244.25,190.77 241.89,190.06 239.76,188.89 237.87,187.26 236.21,185.15 234.78,182.57 225.05,183.67 228.23,189.11 230.14,194.56 230.77,200.00 230.14,205.44 228.23,210.89 225.05,216.33 234.78,217.43 236.21,214.85 237.87,212.74 239.76,211.11 241.89,209.94 244.25,209.23" radius="9.00">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="1"/>
        <request index="3" response="1000000" foes="1000000" cont="1"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="rN" type="priority" x="200.00" y="230.00" incLanes="n1_rN_0 n1_rN_1 n1_rN_2 rE_rN_0 rE_rN_1 rE_rN_2 :rN_w1_0" intLanes=":rN_0_0 :rN_0_1 :rN_6_0 :rN_6_1 :rN_4_0 :rN_4_1 :rN_c0_0" shape="191.00,246.84 209.00,246.84 209.23,244.25 209.94,241.89 211.11,239.76 212.74,237.87 214.85,236.21 217.43,234.78 216.33,225.05 210.89,228.23 205.44,230.14 200.00,230.77 194.56,230.14 189.11,228.23 183.67,225.05 182.57,234.78 185.15,236.21 187.26,237.87 188.89,239.76 190.06,241.89 190.77,244.25" radius="9.00">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="1"/>
        <request index="3" response="1000000" foes="1000000" cont="1"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="rS" type="priority" x="200.00" y="170.00" incLanes="s1_rS_0 s1_rS_1 s1_rS_2 rW_rS_0 rW_rS_1 rW_rS_2 :rS_w1_0" intLanes=":rS_0_0 :rS_0_1 :rS_6_0 :rS_6_1 :rS_4_0 :rS_4_1 :rS_c0_0" shape="216.33,174.95 217.43,165.22 214.85,163.79 212.74,162.13 211.11,160.24 209.94,158.11 209.23,155.75 209.00,153.16 191.00,153.16 190.77,155.75 190.06,158.11 188.89,160.24 187.26,162.13 185.15,163.79 182.57,165.22 183.67,174.95 189.11,171.77 194.56,169.86 200.00,169.23 205.44,169.86 210.89,171.77" radius="9.00">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="1"/>
        <request index="3" response="1000000" foes="1000000" cont="1"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="rW" type="priority" x="170.00" y="200.00" incLanes="rN_rW_0 rN_rW_1 rN_rW_2 m1_rW_0 m1_rW_1 m1_rW_2 :rW_w0_0" intLanes=":rW_6_0 :rW_6_1 :rW_2_0 :rW_2_1 :rW_4_0 :rW_4_1 :rW_c0_0" shape="165.22,217.43 174.95,216.33 171.77,210.89 169.86,205.44 169.23,200.00 169.86,194.56 171.77,189.11 174.95,183.67 165.22,182.57 163.79,185.15 162.13,187.26 160.24,188.89 158.11,190.06 155.75,190.77 153.16,191.00 153.16,209.00 155.75,209.23 158.11,209.94 160.24,211.11 162.13,212.74 163.79,214.85" radius="9.00">
        <request index="0" response="1000000" foes="1000000" cont="1"/>
        <request index="1" response="1000000" foes="1000000" cont="1"/>
        <request index="2" response="0000000" foes="0110000" cont="0"/>
        <request index="3" response="0000000" foes="0100000" cont="0"/>
        <request index="4" response="1000100" foes="1000100" cont="0"/>
        <request index="5" response="1001100" foes="1001100" cont="0"/>
        <request index="6" response="0000000" foes="0110011" cont="0"/>
    </junction>
    <junction id="s1" type="priority" x="200.00" y="70.00" incLanes="rS_s1_0 rS_s1_1 rS_s1_2 se_s1_0 se_s1_1 se_s1_2 sw_s1_0 sw_s1_1 sw_s1_2 :s1_w1_0 :s1_w2_0 :s1_w0_0" intLanes=":s1_10_0 :s1_10_1 :s1_2_0 :s1_3_0 :s1_3_1 :s1_5_0 :s1_5_1 :s1_7_0 :s1_7_1 :s1_9_0 :s1_c0_0 :s1_c1_0 :s1_c2_0" shape="191.00,88.00 209.00,88.00 209.25,85.25 210.00,83.00 211.25,81.25 213.00,80.00 215.25,79.25 218.00,79.00 218.00,61.00 182.00,61.00 182.00,79.00 184.75,79.25 187.00,80.00 188.75,81.25 190.00,83.00 190.75,85.25" radius="9.00">
        <request index="0"  response="1000000000000" foes="1010001100000" cont="1"/>
        <request index="1"  response="1000000000000" foes="1010001100000" cont="1"/>
        <request index="2"  response="0100000000000" foes="0111111100000" cont="0"/>
        <request index="3"  response="0010000000000" foes="0111000000000" cont="0"/>
        <request index="4"  response="0010000000000" foes="0111000000000" cont="0"/>
        <request index="5"  response="0000000000111" foes="1101000000111" cont="0"/>
        <request index="6"  response="0000000000111" foes="1101000000111" cont="0"/>
        <request index="7"  response="0000000000100" foes="1100000000100" cont="0"/>
        <request index="8"  response="0000000000100" foes="1100000000100" cont="0"/>
        <request index="9"  response="0010001111100" foes="1010001111100" cont="0"/>
        <request index="10" response="0000000000111" foes="0001000011111" cont="0"/>
        <request index="11" response="0000111111000" foes="0000111111100" cont="0"/>
        <request index="12" response="0001111100000" foes="0001111100011" cont="0"/>
    </junction>
    <junction id="se" type="traffic_light" x="330.00" y="70.00" incLanes="e1_se_0 e1_se_1 e1_se_2 q1_se_0 q1_se_1 q1_se_2 q2_se_0 q2_se_1 q2_se_2 s1_se_0 s1_se_1 s1_se_2 :se_w1_0 :se_w2_0 :se_w3_0 :se_w0_0" intLanes=":se_16_0 :se_1_0 :se_1_1 :se_17_0 :se_18_0 :se_5_0 :se_5_1 :se_19_0 :se_20_0 :se_9_0 :se_9_1 :se_21_0 :se_22_0 :se_13_0 :se_13_1 :se_23_0 :se_c0_0 :se_c1_0 :se_c2_0 :se_c3_0" shape="321.00,88.00 339.00,88.00 339.25,85.25 340.00,83.00 341.25,81.25 343.00,80.00 345.25,79.25 348.00,79.00 348.00,61.00 345.25,60.75 343.00,60.00 341.25,58.75 340.00,57.00 339.25,54.75 339.00,52.00 321.00,52.00 320.75,54.75 320.00,57.00 318.75,58.75 317.00,60.00 314.75,60.75 312.00,61.00 312.00,79.00 314.75,79.25 317.00,80.00 318.75,81.25 320.00,83.00 320.75,85.25" radius="9.00">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="sw" type="priority" x="70.00" y="70.00" incLanes="w1_sw_0 w1_sw_1 w1_sw_2 s1_sw_0 s1_sw_1 s1_sw_2 t0_sw_0 t0_sw_1 :sw_w1_0 :sw_w2_0 :sw_w0_0" intLanes=":sw_9_0 :sw_1_0 :sw_1_1 :sw_10_0 :sw_10_1 :sw_5_0 :sw_6_0 :sw_6_1 :sw_8_0 :sw_c0_0 :sw_c1_0 :sw_c2_0" shape="61.00,90.17 79.00,90.17 79.25,86.76 80.00,83.97 81.25,81.79 83.00,80.24 85.25,79.31 88.00,79.00 88.00,61.00 78.90,61.39 72.25,62.57 66.94,64.57 61.84,67.43 55.85,71.17 47.83,75.83 53.10,85.48 55.51,84.42 57.49,84.09 59.02,84.50 60.12,85.65 60.78,87.54" radius="9.00">
        <request index="0"  response="100000000000" foes="101000100000" cont="1"/>
        <request index="1"  response="010000000000" foes="011111100000" cont="0"/>
        <request index="2"  response="010000000000" foes="011111100000" cont="0"/>
        <request index="3"  response="001000000000" foes="011100000000" cont="1"/>
        <request index="4"  response="001000000000" foes="011100000000" cont="1"/>
        <request index="5"  response="000000000111" foes="110100000111" cont="0"/>
        <request index="6"  response="000000000110" foes="110000000110" cont="0"/>
        <request index="7"  response="000000000110" foes="110000000110" cont="0"/>
        <request index="8"  response="001000111110" foes="101000111110" cont="0"/>
        <request index="9"  response="000000000111" foes="000100011111" cont="0"/>
        <request index="10" response="000011111000" foes="000011111110" cont="0"/>
        <request index="11" response="000111100000" foes="000111100001" cont="0"/>
    </junction>
    <junction id="t0" type="priority" x="-40.00" y="130.00" incLanes="m1_t0_0 m1_t0_1 sw_t0_0 sw_t0_1 :t0_w1_0" intLanes=":t0_0_0 :t0_2_0 :t0_c0_0" shape="-18.43,135.50 -18.43,124.50 -23.70,114.84 -34.07,121.15 -39.94,126.32 -41.32,130.34 -38.19,133.20 -30.56,134.93" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="w1" type="traffic_light" x="70.00" y="200.00" incLanes="nw_w1_0 nw_w1_1 nw_w1_2 m1_w1_0 m1_w1_1 m1_w1_2 sw_w1_0 sw_w1_1 sw_w1_2 :w1_w1_0 :w1_w2_0 :w1_w0_0" intLanes=":w1_0_0 :w1_0_1 :w1_9_0 :w1_10_0 :w1_10_1 :w1_11_0 :w1_12_0 :w1_7_0 :w1_7_1 :w1_c0_0 :w1_c1_0 :w1_c2_0" shape="61.00,218.00 79.00,218.00 79.25,215.25 80.00,213.00 81.25,211.25 83.00,210.00 85.25,209.25 88.00,209.00 88.00,191.00 85.25,190.75 83.00,190.00 81.25,188.75 80.00,187.00 79.25,184.75 79.00,182.00 61.00,182.00" radius="9.00">
        <request index="0"  response="101000000000" foes="101000100000" cont="0"/>
        <request index="1"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="2"  response="011110100000" foes="011110100000" cont="1"/>
        <request index="3"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="4"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="5"  response="110110000111" foes="110110000111" cont="1"/>
        <request index="6"  response="110000000000" foes="110000000000" cont="1"/>
        <request index="7"  response="101000111000" foes="101000111100" cont="0"/>
        <request index="8"  response="101000110000" foes="101000111100" cont="0"/>
        <request index="9"  response="000000000000" foes="000110011111" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111100011" cont="0"/>
    </junction>
    <junction id="x1.d1" type="priority" x="458.74" y="345.16" incLanes="x1.five.d1_0 x1.five.d1_1 d1_x1_0 d1_x1_1 :x1.d1_w1_0" intLanes=":x1.d1_0_0 :x1.d1_1_0 :x1.d1_c0_0" shape="464.23,344.76 453.24,344.99 464.20,345.90 464.23,345.48 464.24,345.33 464.24,345.18" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="x1.five" type="priority" x="444.78" y="330.00" incLanes="x1.d1.five_0 x1.d1.five_1 five_x1_0 five_x1_1 :x1.five_w1_0" intLanes=":x1.five_0_0 :x1.five_1_0 :x1.five_c0_0" shape="444.49,335.50 445.63,324.56 445.21,324.52 445.07,324.51 444.92,324.50 444.49,324.50" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="y1.d1" type="priority" x="345.16" y="458.74" incLanes="d1_y1_0 d1_y1_1 y1.five.d1_0 y1.five.d1_1 :y1.d1_w1_0" intLanes=":y1.d1_0_0 :y1.d1_1_0 :y1.d1_c0_0" shape="345.90,464.20 344.99,453.24 344.76,464.23 345.18,464.24 345.33,464.24 345.48,464.23" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="y1.five" type="priority" x="330.00" y="444.78" incLanes="y1.d1.five_0 y1.d1.five_1 five_y1_0 five_y1_1 :y1.five_w1_0" intLanes=":y1.five_0_0 :y1.five_1_0 :y1.five_c0_0" shape="324.56,445.63 335.50,444.49 324.50,444.49 324.50,444.92 324.51,445.07 324.52,445.21" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>

    <junction id=":d1_6_0" type="internal" x="451.18" y="436.46" incLanes=":d1_1_0 y1_d1_1" intLanes=":d1_3_0 :d1_4_0 :d1_5_0 :d1_c0_0 :d1_c1_0"/>
    <junction id=":d1_7_0" type="internal" x="436.50" y="439.66" incLanes=":d1_4_0" intLanes=":d1_1_0 :d1_c1_0 :d1_c2_0"/>
    <junction id=":d1_8_0" type="internal" x="449.11" y="433.01" incLanes=":d1_5_0" intLanes=":d1_1_0 :d1_2_0 :d1_3_0 :d1_c0_0 :d1_c2_0"/>
    <junction id=":e1_9_0" type="internal" x="316.00" y="205.82" incLanes=":e1_0_0" intLanes=":e1_c0_0 :e1_c2_0"/>
    <junction id=":e1_10_0" type="internal" x="330.89" y="188.01" incLanes=":e1_5_0 five_e1_1 five_e1_2" intLanes=":e1_1_0 :e1_1_1 :e1_8_0 :e1_c1_0 :e1_c2_0"/>
    <junction id=":e1_11_0" type="internal" x="324.18" y="186.00" incLanes=":e1_6_0" intLanes=":e1_1_0 :e1_1_1 :e1_c1_0 :e1_c2_0"/>
    <junction id=":e1_11_1" type="internal" x="327.68" y="186.00" incLanes=":e1_6_1" intLanes=":e1_1_0 :e1_1_1 :e1_c1_0 :e1_c2_0"/>
    <junction id=":e1_12_0" type="internal" x="331.18" y="214.00" incLanes=":e1_8_0" intLanes=":e1_1_0 :e1_1_1 :e1_3_0 :e1_3_1 :e1_5_0 :e1_c0_0 :e1_c2_0"/>
    <junction id=":five_22_0" type="internal" x="316.00" y="335.85" incLanes=":five_0_0" intLanes=":five_6_0 :five_11_0 :five_11_1 :five_17_0 :five_c0_0 :five_c4_0"/>
    <junction id=":five_23_0" type="internal" x="329.97" y="341.41" incLanes=":five_3_0 e1_five_1" intLanes=":five_6_0 :five_7_0 :five_8_0 :five_11_0 :five_11_1 :five_13_0 :five_14_0 :five_15_0 :five_16_0 :five_19_0 :five_20_0 :five_21_0 :five_c0_0 :five_c2_0"/>
    <junction id=":five_24_0" type="internal" x="329.54" y="347.21" incLanes=":five_4_0 e1_five_1" intLanes=":five_6_0 :five_7_0 :five_8_0 :five_9_0 :five_10_0 :five_15_0 :five_16_0 :five_20_0 :five_21_0 :five_c0_0 :five_c1_0"/>
    <junction id=":five_25_0" type="internal" x="332.20" y="348.28" incLanes=":five_5_0" intLanes=":five_10_0 :five_16_0 :five_21_0 :five_c0_0 :five_c1_0"/>
    <junction id=":five_26_0" type="internal" x="316.00" y="335.55" incLanes=":five_6_0" intLanes=":five_0_0 :five_1_0 :five_1_1 :five_3_0 :five_4_0 :five_10_0 :five_11_0 :five_11_1 :five_16_0 :five_17_0 :five_21_0 :five_c1_0 :five_c4_0"/>
    <junction id=":five_27_0" type="internal" x="328.69" y="316.00" incLanes=":five_7_0" intLanes=":five_1_0 :five_1_1 :five_3_0 :five_4_0 :five_10_0 :five_11_0 :five_11_1 :five_13_0 :five_16_0 :five_17_0 :five_18_0 :five_19_0 :five_20_0 :five_c1_0 :five_c3_0"/>
    <junction id=":five_28_0" type="internal" x="348.28" y="329.27" incLanes=":five_8_0" intLanes=":five_3_0 :five_4_0 :five_10_0 :five_11_0 :five_11_1 :five_13_0 :five_14_0 :five_15_0 :five_19_0 :five_20_0 :five_c1_0 :five_c2_0"/>
    <junction id=":five_29_0" type="internal" x="344.48" y="341.37" incLanes=":five_9_0" intLanes=":five_4_0 :five_15_0 :five_20_0 :five_c1_0 :five_c2_0"/>
    <junction id=":five_30_0" type="internal" x="332.32" y="348.28" incLanes=":five_10_0" intLanes=":five_4_0 :five_5_0 :five_6_0 :five_7_0 :five_8_0 :five_15_0 :five_16_0 :five_20_0 :five_21_0 :five_c0_0 :five_c2_0"/>
    <junction id=":five_31_0" type="internal" x="340.61" y="329.95" incLanes=":five_13_0 n1_five_1" intLanes=":five_1_0 :five_1_1 :five_3_0 :five_7_0 :five_8_0 :five_15_0 :five_16_0 :five_17_0 :five_18_0 :five_19_0 :five_c2_0 :five_c3_0"/>
    <junction id=":five_32_0" type="internal" x="348.28" y="327.70" incLanes=":five_14_0" intLanes=":five_3_0 :five_8_0 :five_19_0 :five_c2_0 :five_c3_0"/>
    <junction id=":five_33_0" type="internal" x="344.48" y="341.37" incLanes=":five_15_0" intLanes=":five_3_0 :five_4_0 :five_8_0 :five_9_0 :five_10_0 :five_11_0 :five_11_1 :five_13_0 :five_19_0 :five_20_0 :five_c1_0 :five_c3_0"/>
    <junction id=":five_34_0" type="internal" x="330.89" y="318.01" incLanes=":five_17_0 y1_five_1" intLanes=":five_0_0 :five_1_0 :five_1_1 :five_6_0 :five_7_0 :five_11_0 :five_11_1 :five_13_0 :five_19_0 :five_20_0 :five_21_0 :five_c3_0 :five_c4_0"/>
    <junction id=":five_35_0" type="internal" x="324.18" y="316.00" incLanes=":five_18_0" intLanes=":five_1_0 :five_1_1 :five_7_0 :five_13_0 :five_c3_0 :five_c4_0"/>
    <junction id=":five_36_0" type="internal" x="319.75" y="329.11" incLanes=":five_20_0 x1_five_1" intLanes=":five_1_0 :five_1_1 :five_3_0 :five_4_0 :five_7_0 :five_8_0 :five_9_0 :five_10_0 :five_11_0 :five_11_1 :five_15_0 :five_16_0 :five_17_0 :five_c1_0 :five_c4_0"/>
    <junction id=":five_37_0" type="internal" x="316.97" y="329.11" incLanes=":five_21_0 x1_five_1" intLanes=":five_1_0 :five_1_1 :five_3_0 :five_4_0 :five_5_0 :five_6_0 :five_10_0 :five_11_0 :five_11_1 :five_16_0 :five_17_0 :five_c0_0 :five_c4_0"/>
    <junction id=":m1_8_0" type="internal" x="138.81" y="200.88" incLanes=":m1_2_0 w1_m1_1 w1_m1_2" intLanes=":m1_4_0 :m1_5_0 :m1_6_0 :m1_6_1 :m1_c0_0 :m1_c1_0"/>
    <junction id=":m1_9_0" type="internal" x="125.86" y="185.65" incLanes=":m1_5_0" intLanes=":m1_2_0 :m1_c1_0 :m1_c2_0"/>
    <junction id=":n1_10_0" type="internal" x="214.00" y="324.18" incLanes=":n1_3_0" intLanes=":n1_8_0 :n1_8_1 :n1_c0_0 :n1_c1_0"/>
    <junction id=":n1_10_1" type="internal" x="214.00" y="327.68" incLanes=":n1_3_1" intLanes=":n1_8_0 :n1_8_1 :n1_c0_0 :n1_c1_0"/>
    <junction id=":rE_6_0" type="internal" x="242.84" y="194.16" incLanes=":rE_2_0" intLanes=":rE_c0_0"/>
    <junction id=":rE_6_1" type="internal" x="242.84" y="197.37" incLanes=":rE_2_1" intLanes=":rE_c0_0"/>
    <junction id=":rN_6_0" type="internal" x="205.84" y="242.84" incLanes=":rN_2_0" intLanes=":rN_c0_0"/>
    <junction id=":rN_6_1" type="internal" x="202.63" y="242.84" incLanes=":rN_2_1" intLanes=":rN_c0_0"/>
    <junction id=":rS_6_0" type="internal" x="194.16" y="157.16" incLanes=":rS_2_0" intLanes=":rS_c0_0"/>
    <junction id=":rS_6_1" type="internal" x="197.37" y="157.16" incLanes=":rS_2_1" intLanes=":rS_c0_0"/>
    <junction id=":rW_6_0" type="internal" x="157.16" y="205.84" incLanes=":rW_0_0" intLanes=":rW_c0_0"/>
    <junction id=":rW_6_1" type="internal" x="157.16" y="202.63" incLanes=":rW_0_1" intLanes=":rW_c0_0"/>
    <junction id=":s1_10_0" type="internal" x="186.00" y="75.82" incLanes=":s1_0_0" intLanes=":s1_5_0 :s1_5_1 :s1_c0_0 :s1_c2_0"/>
    <junction id=":s1_10_1" type="internal" x="186.00" y="72.32" incLanes=":s1_0_1" intLanes=":s1_5_0 :s1_5_1 :s1_c0_0 :s1_c2_0"/>
    <junction id=":se_16_0" type="internal" x="316.00" y="75.82" incLanes=":se_0_0" intLanes=":se_5_0 :se_5_1 :se_11_0 :se_c0_0 :se_c3_0"/>
    <junction id=":se_17_0" type="internal" x="329.11" y="81.99" incLanes=":se_3_0 q2_se_1 q2_se_2" intLanes=":se_5_0 :se_5_1 :se_7_0 :se_8_0 :se_9_0 :se_9_1 :se_13_0 :se_13_1 :se_15_0 :se_c0_0 :se_c1_0"/>
    <junction id=":se_18_0" type="internal" x="335.82" y="84.00" incLanes=":se_4_0" intLanes=":se_9_0 :se_9_1 :se_15_0 :se_c0_0 :se_c1_0"/>
    <junction id=":se_19_0" type="internal" x="341.99" y="70.89" incLanes=":se_7_0 s1_se_1 s1_se_2" intLanes=":se_1_0 :se_1_1 :se_3_0 :se_9_0 :se_9_1 :se_11_0 :se_12_0 :se_13_0 :se_13_1 :se_c1_0 :se_c2_0"/>
    <junction id=":se_20_0" type="internal" x="344.00" y="64.18" incLanes=":se_8_0" intLanes=":se_3_0 :se_13_0 :se_13_1 :se_c1_0 :se_c2_0"/>
    <junction id=":se_21_0" type="internal" x="330.89" y="58.01" incLanes=":se_11_0 e1_se_1 e1_se_2" intLanes=":se_0_0 :se_1_0 :se_1_1 :se_5_0 :se_5_1 :se_7_0 :se_13_0 :se_13_1 :se_15_0 :se_c2_0 :se_c3_0"/>
    <junction id=":se_22_0" type="internal" x="324.18" y="56.00" incLanes=":se_12_0" intLanes=":se_1_0 :se_1_1 :se_7_0 :se_c2_0 :se_c3_0"/>
    <junction id=":se_23_0" type="internal" x="318.01" y="69.11" incLanes=":se_15_0 q1_se_1 q1_se_2" intLanes=":se_1_0 :se_1_1 :se_3_0 :se_4_0 :se_5_0 :se_5_1 :se_9_0 :se_9_1 :se_11_0 :se_c0_0 :se_c3_0"/>
    <junction id=":sw_9_0" type="internal" x="55.07" y="80.75" incLanes=":sw_0_0" intLanes=":sw_5_0 :sw_c0_0 :sw_c2_0"/>
    <junction id=":sw_10_0" type="internal" x="75.74" y="86.17" incLanes=":sw_3_0" intLanes=":sw_8_0 :sw_c0_0 :sw_c1_0"/>
    <junction id=":sw_10_1" type="internal" x="72.25" y="86.17" incLanes=":sw_3_1" intLanes=":sw_8_0 :sw_c0_0 :sw_c1_0"/>
    <junction id=":t0_2_0" type="internal" x="-22.39" y="122.62" z="-0.41" incLanes=":t0_1_0" intLanes=":t0_c0_0"/>
    <junction id=":w1_9_0" type="internal" x="69.11" y="211.99" incLanes=":w1_2_0 sw_w1_1 sw_w1_2" intLanes=":w1_5_0 :w1_7_0 :w1_7_1 :w1_c0_0 :w1_c1_0"/>
    <junction id=":w1_10_0" type="internal" x="75.82" y="214.00" incLanes=":w1_3_0" intLanes=":w1_7_0 :w1_7_1 :w1_c0_0 :w1_c1_0"/>
    <junction id=":w1_10_1" type="internal" x="72.32" y="214.00" incLanes=":w1_3_1" intLanes=":w1_7_0 :w1_7_1 :w1_c0_0 :w1_c1_0"/>
    <junction id=":w1_11_0" type="internal" x="68.82" y="186.00" incLanes=":w1_5_0" intLanes=":w1_0_0 :w1_0_1 :w1_2_0 :w1_7_0 :w1_7_1 :w1_c1_0 :w1_c2_0"/>
    <junction id=":w1_12_0" type="internal" x="84.00" y="194.18" incLanes=":w1_6_0" intLanes=":w1_c1_0 :w1_c2_0"/>

    <connection from="d1_five" to="five_y1" fromLane="1" toLane="1" via=":five_5_0" tl="five" linkIndex="5" dir="r" state="o"/>
    <connection from="d1_five" to="five_n1" fromLane="1" toLane="1" via=":five_6_0" tl="five" linkIndex="6" dir="R" state="o"/>
    <connection from="d1_five" to="five_e1" fromLane="1" toLane="2" via=":five_7_0" tl="five" linkIndex="7" dir="L" state="o"/>
    <connection from="d1_five" to="five_x1" fromLane="1" toLane="1" via=":five_8_0" tl="five" linkIndex="8" dir="l" state="o"/>
    <connection from="d1_x1" to="x1.d1.five" fromLane="1" toLane="1" via=":x1.d1_1_0" dir="s" state="M"/>
    <connection from="d1_y1" to="y1.d1.five" fromLane="1" toLane="1" via=":y1.d1_0_0" dir="s" state="M"/>
    <connection from="e1_five" to="five_x1" fromLane="1" toLane="1" via=":five_14_0" tl="five" linkIndex="14" dir="r" state="o"/>
    <connection from="e1_five" to="five_d1" fromLane="1" toLane="1" via=":five_15_0" tl="five" linkIndex="15" dir="R" state="o"/>
    <connection from="e1_five" to="five_y1" fromLane="1" toLane="1" via=":five_16_0" tl="five" linkIndex="16" dir="s" state="o"/>
    <connection from="e1_five" to="five_n1" fromLane="2" toLane="2" via=":five_17_0" tl="five" linkIndex="17" dir="l" state="o"/>
    <connection from="e1_rE" to="rE_rN" fromLane="1" toLane="1" via=":rE_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e1_rE" to="rE_rN" fromLane="2" toLane="2" via=":rE_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="e1_se" to="se_s1" fromLane="1" toLane="1" via=":se_0_0" tl="se" linkIndex="0" dir="r" state="o"/>
    <connection from="e1_se" to="se_q2" fromLane="1" toLane="1" via=":se_1_0" tl="se" linkIndex="1" dir="s" state="o"/>
    <connection from="e1_se" to="se_q2" fromLane="2" toLane="2" via=":se_1_1" tl="se" linkIndex="2" dir="s" state="o"/>
    <connection from="e1_se" to="se_q1" fromLane="2" toLane="2" via=":se_3_0" tl="se" linkIndex="3" dir="l" state="o"/>
    <connection from="five_d1" to="d1_x1" fromLane="1" toLane="1" via=":d1_2_0" dir="r" state="m"/>
    <connection from="five_d1" to="d1_y1" fromLane="1" toLane="1" via=":d1_3_0" dir="l" state="m"/>
    <connection from="five_e1" to="e1_rE" fromLane="1" toLane="1" via=":e1_0_0" tl="e1" linkIndex="0" dir="r" state="o"/>
    <connection from="five_e1" to="e1_se" fromLane="1" toLane="1" via=":e1_1_0" tl="e1" linkIndex="1" dir="s" state="o"/>
    <connection from="five_e1" to="e1_se" fromLane="2" toLane="2" via=":e1_1_1" tl="e1" linkIndex="2" dir="s" state="o"/>
    <connection from="five_n1" to="n1_nw" fromLane="1" toLane="1" via=":n1_0_0" dir="s" state="m"/>
    <connection from="five_n1" to="n1_nw" fromLane="2" toLane="2" via=":n1_0_1" dir="s" state="m"/>
    <connection from="five_n1" to="n1_rN" fromLane="2" toLane="2" via=":n1_2_0" dir="l" state="m"/>
    <connection from="five_x1" to="x1.five.d1" fromLane="1" toLane="1" via=":x1.five_1_0" dir="s" state="M"/>
    <connection from="five_y1" to="y1.five.d1" fromLane="1" toLane="1" via=":y1.five_1_0" dir="s" state="M"/>
    <connection from="m1_rW" to="rW_rS" fromLane="1" toLane="1" via=":rW_4_0" dir="r" state="m" visibility="9.00"/>
    <connection from="m1_rW" to="rW_rS" fromLane="2" toLane="2" via=":rW_4_1" dir="r" state="m" visibility="9.00"/>
    <connection from="m1_t0" to="t0_sw" fromLane="1" toLane="1" via=":t0_0_0" dir="l" state="M"/>
    <connection from="m1_w1" to="w1_nw" fromLane="1" toLane="1" via=":w1_3_0" tl="w1" linkIndex="3" dir="r" state="o"/>
    <connection from="m1_w1" to="w1_nw" fromLane="2" toLane="2" via=":w1_3_1" tl="w1" linkIndex="4" dir="r" state="o"/>
    <connection from="m1_w1" to="w1_sw" fromLane="2" toLane="2" via=":w1_5_0" tl="w1" linkIndex="5" dir="l" state="o"/>
    <connection from="n1_five" to="five_e1" fromLane="1" toLane="1" via=":five_18_0" tl="five" linkIndex="18" dir="r" state="o"/>
    <connection from="n1_five" to="five_x1" fromLane="1" toLane="1" via=":five_19_0" tl="five" linkIndex="19" dir="s" state="o"/>
    <connection from="n1_five" to="five_d1" fromLane="2" toLane="1" via=":five_20_0" tl="five" linkIndex="20" dir="L" state="o"/>
    <connection from="n1_five" to="five_y1" fromLane="2" toLane="1" via=":five_21_0" tl="five" linkIndex="21" dir="l" state="o"/>
    <connection from="n1_nw" to="nw.n1.w1" fromLane="1" toLane="1" via=":nw.n1_0_0" dir="s" state="M"/>
    <connection from="n1_nw" to="nw.n1.w1" fromLane="2" toLane="2" via=":nw.n1_0_1" dir="s" state="M"/>
    <connection from="n1_rN" to="rN_rW" fromLane="1" toLane="1" via=":rN_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="n1_rN" to="rN_rW" fromLane="2" toLane="2" via=":rN_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="nw.n1.w1" to="nw_w1" fromLane="1" toLane="1" via=":nw.w1_0_0" dir="s" state="M"/>
    <connection from="nw.n1.w1" to="nw_w1" fromLane="2" toLane="2" via=":nw.w1_0_1" dir="s" state="M"/>
    <connection from="nw.w1.n1" to="nw_n1" fromLane="1" toLane="1" via=":nw.n1_2_0" dir="s" state="M"/>
    <connection from="nw.w1.n1" to="nw_n1" fromLane="2" toLane="2" via=":nw.n1_2_1" dir="s" state="M"/>
    <connection from="nw_n1" to="n1_rN" fromLane="1" toLane="1" via=":n1_6_0" dir="r" state="m"/>
    <connection from="nw_n1" to="n1_rN" fromLane="2" toLane="2" via=":n1_6_1" dir="r" state="m"/>
    <connection from="nw_n1" to="n1_five" fromLane="2" toLane="1" via=":n1_8_0" dir="s" state="m"/>
    <connection from="nw_n1" to="n1_five" fromLane="2" toLane="2" via=":n1_8_1" dir="s" state="m"/>
    <connection from="nw_w1" to="w1_sw" fromLane="1" toLane="1" via=":w1_0_0" tl="w1" linkIndex="0" dir="s" state="o"/>
    <connection from="nw_w1" to="w1_sw" fromLane="2" toLane="2" via=":w1_0_1" tl="w1" linkIndex="1" dir="s" state="o"/>
    <connection from="nw_w1" to="w1_m1" fromLane="2" toLane="2" via=":w1_2_0" tl="w1" linkIndex="2" dir="l" state="o"/>
    <connection from="q1.q3.se" to="q1_se" fromLane="1" toLane="1" via=":q1.se_0_0" dir="s" state="M"/>
    <connection from="q1.q3.se" to="q1_se" fromLane="1" toLane="2" via=":q1.se_0_1" dir="s" state="M"/>
    <connection from="q1.se.q3" to="q1_q3" fromLane="1" toLane="1" via=":q1.q3_1_0" dir="s" state="M"/>
    <connection from="q1_q3" to="q3.q1.q2" fromLane="1" toLane="1" via=":q3.q1_0_0" dir="s" state="M"/>
    <connection from="q1_se" to="se_e1" fromLane="1" toLane="1" via=":se_4_0" tl="se" linkIndex="4" dir="r" state="o"/>
    <connection from="q1_se" to="se_s1" fromLane="1" toLane="1" via=":se_5_0" tl="se" linkIndex="5" dir="s" state="o"/>
    <connection from="q1_se" to="se_s1" fromLane="2" toLane="2" via=":se_5_1" tl="se" linkIndex="6" dir="s" state="o"/>
    <connection from="q1_se" to="se_q2" fromLane="2" toLane="2" via=":se_7_0" tl="se" linkIndex="7" dir="l" state="o"/>
    <connection from="q2.q3.se" to="q2_se" fromLane="1" toLane="1" via=":q2.se_2_0" dir="s" state="M"/>
    <connection from="q2.q3.se" to="q2_se" fromLane="1" toLane="2" via=":q2.se_2_1" dir="s" state="M"/>
    <connection from="q2.se.q3" to="q2_q3" fromLane="1" toLane="1" via=":q2.q3_1_0" dir="s" state="M"/>
    <connection from="q2_q3" to="q3.q2.q1" fromLane="1" toLane="1" via=":q3.q2_1_0" dir="s" state="M"/>
    <connection from="q2_se" to="se_q1" fromLane="1" toLane="1" via=":se_8_0" tl="se" linkIndex="8" dir="r" state="o"/>
    <connection from="q2_se" to="se_e1" fromLane="1" toLane="1" via=":se_9_0" tl="se" linkIndex="9" dir="s" state="o"/>
    <connection from="q2_se" to="se_e1" fromLane="2" toLane="2" via=":se_9_1" tl="se" linkIndex="10" dir="s" state="o"/>
    <connection from="q2_se" to="se_s1" fromLane="2" toLane="2" via=":se_11_0" tl="se" linkIndex="11" dir="l" state="o"/>
    <connection from="q3.q1.q2" to="q3_q2" fromLane="1" toLane="1" via=":q3.q2_0_0" dir="s" state="M"/>
    <connection from="q3.q2.q1" to="q3_q1" fromLane="1" toLane="1" via=":q3.q1_1_0" dir="s" state="M"/>
    <connection from="q3_q1" to="q1.q3.se" fromLane="1" toLane="1" via=":q1.q3_0_0" dir="s" state="M"/>
    <connection from="q3_q2" to="q2.q3.se" fromLane="1" toLane="1" via=":q2.q3_0_0" dir="s" state="M"/>
    <connection from="rE_e1" to="e1_se" fromLane="1" toLane="1" via=":e1_6_0" tl="e1" linkIndex="6" dir="r" state="o"/>
    <connection from="rE_e1" to="e1_se" fromLane="2" toLane="2" via=":e1_6_1" tl="e1" linkIndex="7" dir="r" state="o"/>
    <connection from="rE_e1" to="e1_five" fromLane="2" toLane="2" via=":e1_8_0" tl="e1" linkIndex="8" dir="l" state="o"/>
    <connection from="rE_rN" to="rN_n1" fromLane="1" toLane="1" via=":rN_2_0" dir="r" state="m"/>
    <connection from="rE_rN" to="rN_n1" fromLane="1" toLane="2" via=":rN_2_1" dir="r" state="m"/>
    <connection from="rE_rN" to="rN_rW" fromLane="1" toLane="1" via=":rN_4_0" dir="s" state="M"/>
    <connection from="rE_rN" to="rN_rW" fromLane="2" toLane="2" via=":rN_4_1" dir="s" state="M"/>
    <connection from="rN_n1" to="n1_five" fromLane="1" toLane="1" via=":n1_3_0" dir="r" state="m"/>
    <connection from="rN_n1" to="n1_five" fromLane="2" toLane="2" via=":n1_3_1" dir="r" state="m"/>
    <connection from="rN_n1" to="n1_nw" fromLane="2" toLane="2" via=":n1_5_0" dir="l" state="m"/>
    <connection from="rN_rW" to="rW_m1" fromLane="1" toLane="1" via=":rW_0_0" dir="r" state="m"/>
    <connection from="rN_rW" to="rW_m1" fromLane="1" toLane="2" via=":rW_0_1" dir="r" state="m"/>
    <connection from="rN_rW" to="rW_rS" fromLane="1" toLane="1" via=":rW_2_0" dir="s" state="M"/>
    <connection from="rN_rW" to="rW_rS" fromLane="2" toLane="2" via=":rW_2_1" dir="s" state="M"/>
    <connection from="rS_rE" to="rE_e1" fromLane="1" toLane="1" via=":rE_2_0" dir="r" state="m"/>
    <connection from="rS_rE" to="rE_e1" fromLane="1" toLane="2" via=":rE_2_1" dir="r" state="m"/>
    <connection from="rS_rE" to="rE_rN" fromLane="1" toLane="1" via=":rE_4_0" dir="s" state="M"/>
    <connection from="rS_rE" to="rE_rN" fromLane="2" toLane="2" via=":rE_4_1" dir="s" state="M"/>
    <connection from="rS_s1" to="s1_sw" fromLane="1" toLane="1" via=":s1_0_0" dir="r" state="m"/>
    <connection from="rS_s1" to="s1_sw" fromLane="2" toLane="2" via=":s1_0_1" dir="r" state="m"/>
    <connection from="rS_s1" to="s1_se" fromLane="2" toLane="2" via=":s1_2_0" dir="l" state="m"/>
    <connection from="rW_m1" to="m1_w1" fromLane="1" toLane="1" via=":m1_0_0" dir="s" state="M"/>
    <connection from="rW_m1" to="m1_w1" fromLane="2" toLane="2" via=":m1_0_1" dir="s" state="M"/>
    <connection from="rW_m1" to="m1_t0" fromLane="2" toLane="1" via=":m1_2_0" dir="l" state="m"/>
    <connection from="rW_rS" to="rS_s1" fromLane="1" toLane="1" via=":rS_2_0" dir="r" state="m"/>
    <connection from="rW_rS" to="rS_s1" fromLane="1" toLane="2" via=":rS_2_1" dir="r" state="m"/>
    <connection from="rW_rS" to="rS_rE" fromLane="1" toLane="1" via=":rS_4_0" dir="s" state="M"/>
    <connection from="rW_rS" to="rS_rE" fromLane="2" toLane="2" via=":rS_4_1" dir="s" state="M"/>
    <connection from="s1_rS" to="rS_rE" fromLane="1" toLane="1" via=":rS_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="s1_rS" to="rS_rE" fromLane="2" toLane="2" via=":rS_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="s1_se" to="se_q2" fromLane="1" toLane="1" via=":se_12_0" tl="se" linkIndex="12" dir="r" state="o"/>
    <connection from="s1_se" to="se_q1" fromLane="1" toLane="1" via=":se_13_0" tl="se" linkIndex="13" dir="s" state="o"/>
    <connection from="s1_se" to="se_q1" fromLane="2" toLane="2" via=":se_13_1" tl="se" linkIndex="14" dir="s" state="o"/>
    <connection from="s1_se" to="se_e1" fromLane="2" toLane="2" via=":se_15_0" tl="se" linkIndex="15" dir="l" state="o"/>
    <connection from="s1_sw" to="sw_w1" fromLane="1" toLane="1" via=":sw_3_0" dir="r" state="m"/>
    <connection from="s1_sw" to="sw_w1" fromLane="2" toLane="2" via=":sw_3_1" dir="r" state="m"/>
    <connection from="s1_sw" to="sw_t0" fromLane="2" toLane="1" via=":sw_5_0" dir="s" state="m"/>
    <connection from="se_e1" to="e1_five" fromLane="1" toLane="1" via=":e1_3_0" tl="e1" linkIndex="3" dir="s" state="o"/>
    <connection from="se_e1" to="e1_five" fromLane="2" toLane="2" via=":e1_3_1" tl="e1" linkIndex="4" dir="s" state="o"/>
    <connection from="se_e1" to="e1_rE" fromLane="2" toLane="2" via=":e1_5_0" tl="e1" linkIndex="5" dir="l" state="o"/>
    <connection from="se_q1" to="q1.se.q3" fromLane="1" toLane="1" via=":q1.se_2_0" dir="s" state="M"/>
    <connection from="se_q1" to="q1.se.q3" fromLane="2" toLane="2" via=":q1.se_2_1" dir="s" state="M"/>
    <connection from="se_q2" to="q2.se.q3" fromLane="1" toLane="1" via=":q2.se_0_0" dir="s" state="M"/>
    <connection from="se_q2" to="q2.se.q3" fromLane="2" toLane="2" via=":q2.se_0_1" dir="s" state="M"/>
    <connection from="se_s1" to="s1_rS" fromLane="1" toLane="1" via=":s1_3_0" dir="r" state="m"/>
    <connection from="se_s1" to="s1_rS" fromLane="2" toLane="2" via=":s1_3_1" dir="r" state="m"/>
    <connection from="se_s1" to="s1_sw" fromLane="2" toLane="1" via=":s1_5_0" dir="s" state="m"/>
    <connection from="se_s1" to="s1_sw" fromLane="2" toLane="2" via=":s1_5_1" dir="s" state="m"/>
    <connection from="sw_s1" to="s1_se" fromLane="1" toLane="1" via=":s1_7_0" dir="s" state="m"/>
    <connection from="sw_s1" to="s1_se" fromLane="2" toLane="2" via=":s1_7_1" dir="s" state="m"/>
    <connection from="sw_s1" to="s1_rS" fromLane="2" toLane="2" via=":s1_9_0" dir="l" state="m"/>
    <connection from="sw_t0" to="t0_m1" fromLane="1" toLane="1" via=":t0_1_0" dir="r" state="m"/>
    <connection from="sw_w1" to="w1_m1" fromLane="1" toLane="1" via=":w1_6_0" tl="w1" linkIndex="6" dir="r" state="o"/>
    <connection from="sw_w1" to="w1_nw" fromLane="1" toLane="1" via=":w1_7_0" tl="w1" linkIndex="7" dir="s" state="o"/>
    <connection from="sw_w1" to="w1_nw" fromLane="2" toLane="2" via=":w1_7_1" tl="w1" linkIndex="8" dir="s" state="o"/>
    <connection from="t0_m1" to="m1_rW" fromLane="1" toLane="1" via=":m1_3_0" dir="r" state="m"/>
    <connection from="t0_m1" to="m1_w1" fromLane="1" toLane="2" via=":m1_4_0" dir="l" state="m"/>
    <connection from="t0_sw" to="sw_s1" fromLane="1" toLane="1" via=":sw_6_0" dir="s" state="m"/>
    <connection from="t0_sw" to="sw_s1" fromLane="1" toLane="2" via=":sw_6_1" dir="s" state="m"/>
    <connection from="t0_sw" to="sw_w1" fromLane="1" toLane="2" via=":sw_8_0" dir="l" state="m"/>
    <connection from="w1_m1" to="m1_t0" fromLane="1" toLane="1" via=":m1_5_0" dir="r" state="m"/>
    <connection from="w1_m1" to="m1_rW" fromLane="1" toLane="1" via=":m1_6_0" dir="s" state="M"/>
    <connection from="w1_m1" to="m1_rW" fromLane="2" toLane="2" via=":m1_6_1" dir="s" state="M"/>
    <connection from="w1_nw" to="nw.w1.n1" fromLane="1" toLane="1" via=":nw.w1_2_0" dir="s" state="M"/>
    <connection from="w1_nw" to="nw.w1.n1" fromLane="2" toLane="2" via=":nw.w1_2_1" dir="s" state="M"/>
    <connection from="w1_sw" to="sw_t0" fromLane="1" toLane="1" via=":sw_0_0" dir="r" state="m"/>
    <connection from="w1_sw" to="sw_s1" fromLane="1" toLane="1" via=":sw_1_0" dir="l" state="m"/>
    <connection from="w1_sw" to="sw_s1" fromLane="2" toLane="2" via=":sw_1_1" dir="l" state="m"/>
    <connection from="x1.d1.five" to="x1_five" fromLane="1" toLane="1" via=":x1.five_0_0" dir="s" state="M"/>
    <connection from="x1.five.d1" to="x1_d1" fromLane="1" toLane="1" via=":x1.d1_0_0" dir="s" state="M"/>
    <connection from="x1_d1" to="d1_y1" fromLane="1" toLane="1" via=":d1_0_0" dir="L" state="M"/>
    <connection from="x1_d1" to="d1_five" fromLane="1" toLane="1" via=":d1_1_0" dir="l" state="m"/>
    <connection from="x1_five" to="five_d1" fromLane="1" toLane="1" via=":five_9_0" tl="five" linkIndex="9" dir="r" state="o"/>
    <connection from="x1_five" to="five_y1" fromLane="1" toLane="1" via=":five_10_0" tl="five" linkIndex="10" dir="R" state="o"/>
    <connection from="x1_five" to="five_n1" fromLane="1" toLane="1" via=":five_11_0" tl="five" linkIndex="11" dir="s" state="o"/>
    <connection from="x1_five" to="five_n1" fromLane="1" toLane="2" via=":five_11_1" tl="five" linkIndex="12" dir="s" state="o"/>
    <connection from="x1_five" to="five_e1" fromLane="1" toLane="2" via=":five_13_0" tl="five" linkIndex="13" dir="l" state="o"/>
    <connection from="y1.d1.five" to="y1_five" fromLane="1" toLane="1" via=":y1.five_0_0" dir="s" state="M"/>
    <connection from="y1.five.d1" to="y1_d1" fromLane="1" toLane="1" via=":y1.d1_1_0" dir="s" state="M"/>
    <connection from="y1_d1" to="d1_five" fromLane="1" toLane="1" via=":d1_4_0" dir="r" state="m"/>
    <connection from="y1_d1" to="d1_x1" fromLane="1" toLane="1" via=":d1_5_0" dir="R" state="M"/>
    <connection from="y1_five" to="five_n1" fromLane="1" toLane="1" via=":five_0_0" tl="five" linkIndex="0" dir="r" state="o"/>
    <connection from="y1_five" to="five_e1" fromLane="1" toLane="1" via=":five_1_0" tl="five" linkIndex="1" dir="s" state="o"/>
    <connection from="y1_five" to="five_e1" fromLane="1" toLane="2" via=":five_1_1" tl="five" linkIndex="2" dir="s" state="o"/>
    <connection from="y1_five" to="five_x1" fromLane="1" toLane="1" via=":five_3_0" tl="five" linkIndex="3" dir="L" state="o"/>
    <connection from="y1_five" to="five_d1" fromLane="1" toLane="1" via=":five_4_0" tl="five" linkIndex="4" dir="l" state="o"/>

    <connection from=":d1_0" to="d1_y1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":d1_1" to="d1_five" fromLane="0" toLane="1" via=":d1_6_0" dir="l" state="m"/>
    <connection from=":d1_6" to="d1_five" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":d1_2" to="d1_x1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":d1_3" to="d1_y1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":d1_4" to="d1_five" fromLane="0" toLane="1" via=":d1_7_0" dir="r" state="m"/>
    <connection from=":d1_7" to="d1_five" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":d1_5" to="d1_x1" fromLane="0" toLane="1" via=":d1_8_0" dir="R" state="m"/>
    <connection from=":d1_8" to="d1_x1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":e1_0" to="e1_rE" fromLane="0" toLane="1" via=":e1_9_0" dir="r" state="m"/>
    <connection from=":e1_9" to="e1_rE" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":e1_1" to="e1_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e1_1" to="e1_se" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":e1_3" to="e1_five" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e1_3" to="e1_five" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":e1_5" to="e1_rE" fromLane="0" toLane="2" via=":e1_10_0" dir="l" state="m"/>
    <connection from=":e1_10" to="e1_rE" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":e1_6" to="e1_se" fromLane="0" toLane="1" via=":e1_11_0" dir="r" state="m"/>
    <connection from=":e1_11" to="e1_se" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":e1_6" to="e1_se" fromLane="1" toLane="2" via=":e1_11_1" dir="r" state="m"/>
    <connection from=":e1_11" to="e1_se" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":e1_8" to="e1_five" fromLane="0" toLane="2" via=":e1_12_0" dir="l" state="m"/>
    <connection from=":e1_12" to="e1_five" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":five_0" to="five_n1" fromLane="0" toLane="1" via=":five_22_0" dir="r" state="m"/>
    <connection from=":five_22" to="five_n1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":five_1" to="five_e1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":five_1" to="five_e1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":five_3" to="five_x1" fromLane="0" toLane="1" via=":five_23_0" dir="L" state="m"/>
    <connection from=":five_23" to="five_x1" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":five_4" to="five_d1" fromLane="0" toLane="1" via=":five_24_0" dir="l" state="m"/>
    <connection from=":five_24" to="five_d1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":five_5" to="five_y1" fromLane="0" toLane="1" via=":five_25_0" dir="r" state="m"/>
    <connection from=":five_25" to="five_y1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":five_6" to="five_n1" fromLane="0" toLane="1" via=":five_26_0" dir="R" state="m"/>
    <connection from=":five_26" to="five_n1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":five_7" to="five_e1" fromLane="0" toLane="2" via=":five_27_0" dir="L" state="m"/>
    <connection from=":five_27" to="five_e1" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":five_8" to="five_x1" fromLane="0" toLane="1" via=":five_28_0" dir="l" state="m"/>
    <connection from=":five_28" to="five_x1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":five_9" to="five_d1" fromLane="0" toLane="1" via=":five_29_0" dir="r" state="m"/>
    <connection from=":five_29" to="five_d1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":five_10" to="five_y1" fromLane="0" toLane="1" via=":five_30_0" dir="R" state="m"/>
    <connection from=":five_30" to="five_y1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":five_11" to="five_n1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":five_11" to="five_n1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":five_13" to="five_e1" fromLane="0" toLane="2" via=":five_31_0" dir="l" state="m"/>
    <connection from=":five_31" to="five_e1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":five_14" to="five_x1" fromLane="0" toLane="1" via=":five_32_0" dir="r" state="m"/>
    <connection from=":five_32" to="five_x1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":five_15" to="five_d1" fromLane="0" toLane="1" via=":five_33_0" dir="R" state="m"/>
    <connection from=":five_33" to="five_d1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":five_16" to="five_y1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":five_17" to="five_n1" fromLane="0" toLane="2" via=":five_34_0" dir="l" state="m"/>
    <connection from=":five_34" to="five_n1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":five_18" to="five_e1" fromLane="0" toLane="1" via=":five_35_0" dir="r" state="m"/>
    <connection from=":five_35" to="five_e1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":five_19" to="five_x1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":five_20" to="five_d1" fromLane="0" toLane="1" via=":five_36_0" dir="L" state="m"/>
    <connection from=":five_36" to="five_d1" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":five_21" to="five_y1" fromLane="0" toLane="1" via=":five_37_0" dir="l" state="m"/>
    <connection from=":five_37" to="five_y1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m1_0" to="m1_w1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m1_0" to="m1_w1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m1_2" to="m1_t0" fromLane="0" toLane="1" via=":m1_8_0" dir="l" state="m"/>
    <connection from=":m1_8" to="m1_t0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m1_3" to="m1_rW" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":m1_4" to="m1_w1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":m1_5" to="m1_t0" fromLane="0" toLane="1" via=":m1_9_0" dir="r" state="m"/>
    <connection from=":m1_9" to="m1_t0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m1_6" to="m1_rW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m1_6" to="m1_rW" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n1_0" to="n1_nw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1_0" to="n1_nw" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n1_2" to="n1_rN" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n1_3" to="n1_five" fromLane="0" toLane="1" via=":n1_10_0" dir="r" state="m"/>
    <connection from=":n1_10" to="n1_five" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n1_3" to="n1_five" fromLane="1" toLane="2" via=":n1_10_1" dir="r" state="m"/>
    <connection from=":n1_10" to="n1_five" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":n1_5" to="n1_nw" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n1_6" to="n1_rN" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n1_6" to="n1_rN" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":n1_8" to="n1_five" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1_8" to="n1_five" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":nw.n1_0" to="nw.n1.w1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nw.n1_0" to="nw.n1.w1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":nw.n1_2" to="nw_n1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nw.n1_2" to="nw_n1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":nw.w1_0" to="nw_w1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nw.w1_0" to="nw_w1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":nw.w1_2" to="nw.w1.n1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nw.w1_2" to="nw.w1.n1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":q1.q3_0" to="q1.q3.se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":q1.q3_1" to="q1_q3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":q1.se_0" to="q1_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":q1.se_0" to="q1_se" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":q1.se_2" to="q1.se.q3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":q1.se_2" to="q1.se.q3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":q2.q3_0" to="q2.q3.se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":q2.q3_1" to="q2_q3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":q2.se_0" to="q2.se.q3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":q2.se_0" to="q2.se.q3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":q2.se_2" to="q2_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":q2.se_2" to="q2_se" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":q3.q1_0" to="q3.q1.q2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":q3.q1_1" to="q3_q1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":q3.q2_0" to="q3_q2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":q3.q2_1" to="q3.q2.q1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rE_0" to="rE_rN" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rE_0" to="rE_rN" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":rE_2" to="rE_e1" fromLane="0" toLane="1" via=":rE_6_0" dir="r" state="m"/>
    <connection from=":rE_6" to="rE_e1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rE_2" to="rE_e1" fromLane="1" toLane="2" via=":rE_6_1" dir="r" state="m"/>
    <connection from=":rE_6" to="rE_e1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":rE_4" to="rE_rN" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rE_4" to="rE_rN" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":rN_0" to="rN_rW" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rN_0" to="rN_rW" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":rN_2" to="rN_n1" fromLane="0" toLane="1" via=":rN_6_0" dir="r" state="m"/>
    <connection from=":rN_6" to="rN_n1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rN_2" to="rN_n1" fromLane="1" toLane="2" via=":rN_6_1" dir="r" state="m"/>
    <connection from=":rN_6" to="rN_n1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":rN_4" to="rN_rW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rN_4" to="rN_rW" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":rS_0" to="rS_rE" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rS_0" to="rS_rE" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":rS_2" to="rS_s1" fromLane="0" toLane="1" via=":rS_6_0" dir="r" state="m"/>
    <connection from=":rS_6" to="rS_s1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rS_2" to="rS_s1" fromLane="1" toLane="2" via=":rS_6_1" dir="r" state="m"/>
    <connection from=":rS_6" to="rS_s1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":rS_4" to="rS_rE" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rS_4" to="rS_rE" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":rW_0" to="rW_m1" fromLane="0" toLane="1" via=":rW_6_0" dir="r" state="m"/>
    <connection from=":rW_6" to="rW_m1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rW_0" to="rW_m1" fromLane="1" toLane="2" via=":rW_6_1" dir="r" state="m"/>
    <connection from=":rW_6" to="rW_m1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":rW_2" to="rW_rS" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rW_2" to="rW_rS" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":rW_4" to="rW_rS" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rW_4" to="rW_rS" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":s1_0" to="s1_sw" fromLane="0" toLane="1" via=":s1_10_0" dir="r" state="m"/>
    <connection from=":s1_10" to="s1_sw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":s1_0" to="s1_sw" fromLane="1" toLane="2" via=":s1_10_1" dir="r" state="m"/>
    <connection from=":s1_10" to="s1_sw" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":s1_2" to="s1_se" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":s1_3" to="s1_rS" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":s1_3" to="s1_rS" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":s1_5" to="s1_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s1_5" to="s1_sw" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":s1_7" to="s1_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s1_7" to="s1_se" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":s1_9" to="s1_rS" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":se_0" to="se_s1" fromLane="0" toLane="1" via=":se_16_0" dir="r" state="m"/>
    <connection from=":se_16" to="se_s1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":se_1" to="se_q2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":se_1" to="se_q2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":se_3" to="se_q1" fromLane="0" toLane="2" via=":se_17_0" dir="l" state="m"/>
    <connection from=":se_17" to="se_q1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":se_4" to="se_e1" fromLane="0" toLane="1" via=":se_18_0" dir="r" state="m"/>
    <connection from=":se_18" to="se_e1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":se_5" to="se_s1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":se_5" to="se_s1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":se_7" to="se_q2" fromLane="0" toLane="2" via=":se_19_0" dir="l" state="m"/>
    <connection from=":se_19" to="se_q2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":se_8" to="se_q1" fromLane="0" toLane="1" via=":se_20_0" dir="r" state="m"/>
    <connection from=":se_20" to="se_q1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":se_9" to="se_e1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":se_9" to="se_e1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":se_11" to="se_s1" fromLane="0" toLane="2" via=":se_21_0" dir="l" state="m"/>
    <connection from=":se_21" to="se_s1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":se_12" to="se_q2" fromLane="0" toLane="1" via=":se_22_0" dir="r" state="m"/>
    <connection from=":se_22" to="se_q2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":se_13" to="se_q1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":se_13" to="se_q1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":se_15" to="se_e1" fromLane="0" toLane="2" via=":se_23_0" dir="l" state="m"/>
    <connection from=":se_23" to="se_e1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":sw_0" to="sw_t0" fromLane="0" toLane="1" via=":sw_9_0" dir="r" state="m"/>
    <connection from=":sw_9" to="sw_t0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":sw_1" to="sw_s1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":sw_1" to="sw_s1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":sw_3" to="sw_w1" fromLane="0" toLane="1" via=":sw_10_0" dir="r" state="m"/>
    <connection from=":sw_10" to="sw_w1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":sw_3" to="sw_w1" fromLane="1" toLane="2" via=":sw_10_1" dir="r" state="m"/>
    <connection from=":sw_10" to="sw_w1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":sw_5" to="sw_t0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sw_6" to="sw_s1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sw_6" to="sw_s1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":sw_8" to="sw_w1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":t0_0" to="t0_sw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":t0_1" to="t0_m1" fromLane="0" toLane="1" via=":t0_2_0" dir="r" state="m"/>
    <connection from=":t0_2" to="t0_m1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":w1_0" to="w1_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":w1_0" to="w1_sw" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":w1_2" to="w1_m1" fromLane="0" toLane="2" via=":w1_9_0" dir="l" state="m"/>
    <connection from=":w1_9" to="w1_m1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":w1_3" to="w1_nw" fromLane="0" toLane="1" via=":w1_10_0" dir="r" state="m"/>
    <connection from=":w1_10" to="w1_nw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":w1_3" to="w1_nw" fromLane="1" toLane="2" via=":w1_10_1" dir="r" state="m"/>
    <connection from=":w1_10" to="w1_nw" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":w1_5" to="w1_sw" fromLane="0" toLane="2" via=":w1_11_0" dir="l" state="m"/>
    <connection from=":w1_11" to="w1_sw" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":w1_6" to="w1_m1" fromLane="0" toLane="1" via=":w1_12_0" dir="r" state="m"/>
    <connection from=":w1_12" to="w1_m1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":w1_7" to="w1_nw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":w1_7" to="w1_nw" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":x1.d1_0" to="x1_d1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x1.d1_1" to="x1.d1.five" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x1.five_0" to="x1_five" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":x1.five_1" to="x1.five.d1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":y1.d1_0" to="y1.d1.five" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":y1.d1_1" to="y1_d1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":y1.five_0" to="y1_five" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":y1.five_1" to="y1.five.d1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":d1_c0" to=":d1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_c1" to=":d1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_c2" to=":d1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_w0" to=":d1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d1_w0" to="d1_y1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x1_d1" to=":d1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_w1" to=":d1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d1_w1" to="d1_x1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="five_d1" to=":d1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_w2" to=":d1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d1_w2" to="d1_five" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="y1_d1" to=":d1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_c0" to=":e1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_c1" to=":e1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_c2" to=":e1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_w0" to=":e1_c2" fromLane="0" toLane="0" tl="e1" linkIndex="11" dir="s" state="M"/>
    <connection from=":e1_w0" to="e1_rE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="five_e1" to=":e1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_w1" to=":e1_c0" fromLane="0" toLane="0" tl="e1" linkIndex="9" dir="s" state="M"/>
    <connection from=":e1_w1" to="e1_five" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se_e1" to=":e1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_w2" to=":e1_c1" fromLane="0" toLane="0" tl="e1" linkIndex="10" dir="s" state="M"/>
    <connection from=":e1_w2" to="e1_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rE_e1" to=":e1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_c0" to=":five_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_c1" to=":five_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_c2" to=":five_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_c3" to=":five_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_c4" to=":five_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_w0" to=":five_c4" fromLane="0" toLane="0" tl="five" linkIndex="26" dir="s" state="M"/>
    <connection from=":five_w0" to="five_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="y1_five" to=":five_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_w1" to=":five_c0" fromLane="0" toLane="0" tl="five" linkIndex="22" dir="s" state="M"/>
    <connection from=":five_w1" to="five_y1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d1_five" to=":five_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_w2" to=":five_c1" fromLane="0" toLane="0" tl="five" linkIndex="23" dir="s" state="M"/>
    <connection from=":five_w2" to="five_d1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x1_five" to=":five_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_w3" to=":five_c2" fromLane="0" toLane="0" tl="five" linkIndex="24" dir="s" state="M"/>
    <connection from=":five_w3" to="five_x1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e1_five" to=":five_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":five_w4" to=":five_c3" fromLane="0" toLane="0" tl="five" linkIndex="25" dir="s" state="M"/>
    <connection from=":five_w4" to="five_e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n1_five" to=":five_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1_c0" to=":m1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1_c1" to=":m1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1_c2" to=":m1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1_w0" to=":m1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m1_w0" to="m1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rW_m1" to=":m1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1_w1" to=":m1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m1_w1" to="m1_rW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t0_m1" to=":m1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1_w2" to=":m1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":m1_w2" to="m1_t0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w1_m1" to=":m1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_c0" to=":n1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_c1" to=":n1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_c2" to=":n1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w0" to=":n1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n1_w0" to="n1_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="five_n1" to=":n1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w1" to=":n1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n1_w1" to="n1_five" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rN_n1" to=":n1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w2" to=":n1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n1_w2" to="n1_rN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw_n1" to=":n1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw.n1_c0" to=":nw.n1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw.n1_w0" to="nw.n1.w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n1_nw" to=":nw.n1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw.n1_w1" to=":nw.n1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nw.n1_w1" to="nw_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw.w1.n1" to=":nw.n1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw.w1_c0" to=":nw.w1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw.w1_w0" to="nw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw.n1.w1" to=":nw.w1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw.w1_w1" to=":nw.w1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nw.w1_w1" to="nw.w1.n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w1_nw" to=":nw.w1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q1.q3_c0" to=":q1.q3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q1.q3_w0" to="q1.q3.se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="q3_q1" to=":q1.q3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q1.q3_w1" to=":q1.q3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":q1.q3_w1" to="q1_q3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="q1.se.q3" to=":q1.q3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q1.se_c0" to=":q1.se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q1.se_w0" to="q1_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="q1.q3.se" to=":q1.se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q1.se_w1" to=":q1.se_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":q1.se_w1" to="q1.se.q3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se_q1" to=":q1.se_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q2.q3_c0" to=":q2.q3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q2.q3_w0" to="q2.q3.se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="q3_q2" to=":q2.q3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q2.q3_w1" to=":q2.q3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":q2.q3_w1" to="q2_q3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="q2.se.q3" to=":q2.q3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q2.se_c0" to=":q2.se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q2.se_w0" to="q2.se.q3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se_q2" to=":q2.se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q2.se_w1" to=":q2.se_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":q2.se_w1" to="q2_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="q2.q3.se" to=":q2.se_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q3.q1_c0" to=":q3.q1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q3.q1_w0" to="q3.q1.q2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="q1_q3" to=":q3.q1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q3.q1_w1" to=":q3.q1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":q3.q1_w1" to="q3_q1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="q3.q2.q1" to=":q3.q1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q3.q2_c0" to=":q3.q2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q3.q2_w0" to="q3_q2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="q3.q1.q2" to=":q3.q2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":q3.q2_w1" to=":q3.q2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":q3.q2_w1" to="q3.q2.q1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="q2_q3" to=":q3.q2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_c0" to=":rE_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_w0" to="rE_rN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e1_rE" to=":rE_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_w1" to=":rE_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_w1" to="rE_e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rS_rE" to=":rE_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_c0" to=":rN_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_w0" to="rN_rW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n1_rN" to=":rN_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_w1" to=":rN_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_w1" to="rN_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rE_rN" to=":rN_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_c0" to=":rS_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_w0" to="rS_rE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1_rS" to=":rS_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_w1" to=":rS_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_w1" to="rS_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rW_rS" to=":rS_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_c0" to=":rW_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_w0" to=":rW_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_w0" to="rW_m1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rN_rW" to=":rW_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_w1" to="rW_rS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m1_rW" to=":rW_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_c0" to=":s1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_c1" to=":s1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_c2" to=":s1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_w0" to=":s1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":s1_w0" to="s1_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rS_s1" to=":s1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_w1" to=":s1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":s1_w1" to="s1_rS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se_s1" to=":s1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_w2" to=":s1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":s1_w2" to="s1_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sw_s1" to=":s1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_c0" to=":se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_c1" to=":se_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_c2" to=":se_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_c3" to=":se_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_w0" to=":se_c3" fromLane="0" toLane="0" tl="se" linkIndex="19" dir="s" state="M"/>
    <connection from=":se_w0" to="se_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e1_se" to=":se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_w1" to=":se_c0" fromLane="0" toLane="0" tl="se" linkIndex="16" dir="s" state="M"/>
    <connection from=":se_w1" to="se_e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="q1_se" to=":se_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_w2" to=":se_c1" fromLane="0" toLane="0" tl="se" linkIndex="17" dir="s" state="M"/>
    <connection from=":se_w2" to="se_q1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="q2_se" to=":se_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_w3" to=":se_c2" fromLane="0" toLane="0" tl="se" linkIndex="18" dir="s" state="M"/>
    <connection from=":se_w3" to="se_q2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1_se" to=":se_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_c0" to=":sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_c1" to=":sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_c2" to=":sw_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w0" to=":sw_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sw_w0" to="sw_t0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w1_sw" to=":sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w1" to=":sw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sw_w1" to="sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1_sw" to=":sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w2" to=":sw_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sw_w2" to="sw_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="t0_sw" to=":sw_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t0_c0" to=":t0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t0_w0" to="t0_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m1_t0" to=":t0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t0_w1" to=":t0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":t0_w1" to="t0_m1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sw_t0" to=":t0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_c0" to=":w1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_c1" to=":w1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_c2" to=":w1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_w0" to=":w1_c2" fromLane="0" toLane="0" tl="w1" linkIndex="11" dir="s" state="M"/>
    <connection from=":w1_w0" to="w1_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw_w1" to=":w1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_w1" to=":w1_c0" fromLane="0" toLane="0" tl="w1" linkIndex="9" dir="s" state="M"/>
    <connection from=":w1_w1" to="w1_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m1_w1" to=":w1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_w2" to=":w1_c1" fromLane="0" toLane="0" tl="w1" linkIndex="10" dir="s" state="M"/>
    <connection from=":w1_w2" to="w1_m1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sw_w1" to=":w1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1.d1_c0" to=":x1.d1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1.d1_w0" to="x1_d1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x1.five.d1" to=":x1.d1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1.d1_w1" to=":x1.d1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":x1.d1_w1" to="x1.d1.five" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d1_x1" to=":x1.d1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1.five_c0" to=":x1.five_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1.five_w0" to="x1_five" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="x1.d1.five" to=":x1.five_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1.five_w1" to=":x1.five_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":x1.five_w1" to="x1.five.d1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="five_x1" to=":x1.five_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":y1.d1_c0" to=":y1.d1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":y1.d1_w0" to="y1.d1.five" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d1_y1" to=":y1.d1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":y1.d1_w1" to=":y1.d1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":y1.d1_w1" to="y1_d1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="y1.five.d1" to=":y1.d1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":y1.five_c0" to=":y1.five_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":y1.five_w0" to="y1_five" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="y1.d1.five" to=":y1.five_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":y1.five_w1" to=":y1.five_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":y1.five_w1" to="y1.five.d1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="five_y1" to=":y1.five_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="rE rN rS rW" edges="rE_rN rN_rW rS_rE rW_rS"/>

</net>
