<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="70.00,70.00,460.00,460.00" origBoundary="70.00,70.00,460.00,460.00" projParameter="!"/>

    <edge id=":d1_0" function="internal">
        <lane id=":d1_0_0" index="0" disallow="pedestrian" speed="11.07" length="24.53" width="3.20" shape="452.69,436.97 451.26,443.39 448.16,448.16 443.39,451.26 436.97,452.69"/>
    </edge>
    <edge id=":d1_1" function="internal">
        <lane id=":d1_1_0" index="0" disallow="pedestrian" speed="7.91" length="10.09" width="3.20" shape="452.69,436.97 451.35,443.49 449.08,446.06"/>
    </edge>
    <edge id=":d1_6" function="internal">
        <lane id=":d1_6_0" index="0" disallow="pedestrian" speed="7.91" length="11.20" width="3.20" shape="449.08,446.06 448.71,446.47 444.77,445.91 439.53,441.79"/>
    </edge>
    <edge id=":d1_2" function="internal">
        <lane id=":d1_2_0" index="0" disallow="pedestrian" speed="6.21" length="12.48" width="3.20" shape="441.79,439.53 444.86,441.94 447.17,442.27 448.72,440.53 449.50,436.70"/>
    </edge>
    <edge id=":d1_3" function="internal">
        <lane id=":d1_3_0" index="0" disallow="pedestrian" speed="7.91" length="21.29" width="3.20" shape="441.79,439.53 445.91,444.77 446.47,448.71 443.49,451.35 436.97,452.69"/>
    </edge>
    <edge id=":d1_4" function="internal">
        <lane id=":d1_4_0" index="0" disallow="pedestrian" speed="6.21" length="8.42" width="3.20" shape="436.70,449.50 440.53,448.72 442.27,447.17 441.96,445.01"/>
    </edge>
    <edge id=":d1_5" function="internal">
        <lane id=":d1_5_0" index="0" disallow="pedestrian" speed="10.03" length="15.94" width="3.20" shape="436.70,449.50 441.93,448.33 445.81,445.81 448.33,441.93 448.62,440.64"/>
    </edge>
    <edge id=":d1_7" function="internal">
        <lane id=":d1_7_0" index="0" disallow="pedestrian" speed="6.21" length="4.06" width="3.20" shape="441.96,445.01 441.94,444.86 439.53,441.79"/>
    </edge>
    <edge id=":d1_8" function="internal">
        <lane id=":d1_8_0" index="0" disallow="pedestrian" speed="10.03" length="4.04" width="3.20" shape="448.62,440.64 449.50,436.70"/>
    </edge>
    <edge id=":d1_c0" function="crossing" crossingEdges="d1_x1 x1_d1">
        <lane id=":d1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="447.74,438.56 454.12,439.09" outlineShape="447.91,436.57 454.39,437.11 455.59,441.22 456.28,437.27 454.29,437.10 453.95,441.09 447.58,440.55 445.58,440.18 446.40,440.17 447.12,439.57 447.62,438.37"/>
    </edge>
    <edge id=":d1_c1" function="crossing" crossingEdges="d1_five five_d1">
        <lane id=":d1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="439.81,444.33 444.33,439.81" outlineShape="438.32,442.99 442.99,438.32 444.30,439.58 445.46,440.18 446.40,440.17 447.03,439.65 445.75,441.22 441.22,445.75 439.65,447.03 440.17,446.40 440.18,445.46 439.58,444.30"/>
    </edge>
    <edge id=":d1_c2" function="crossing" crossingEdges="d1_y1 y1_d1">
        <lane id=":d1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="439.09,454.12 438.56,447.74" outlineShape="437.10,454.29 436.57,447.91 436.56,447.81 438.37,447.62 439.57,447.12 440.17,446.40 440.18,445.58 440.55,447.58 441.09,453.95 441.06,453.60"/>
    </edge>
    <edge id=":d1_w0" function="walkingarea">
        <lane id=":d1_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.36" width="4.00" shape="437.10,454.29 437.27,456.28 442.67,455.34 447.18,453.52 450.79,450.79 453.52,447.18 455.34,442.67 456.28,437.27 454.29,437.10 453.44,441.98 451.79,446.06 449.33,449.33 446.06,451.79 441.98,453.44"/>
    </edge>
    <edge id=":d1_w1" function="walkingarea">
        <lane id=":d1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="447.91,436.57 445.92,436.40 444.33,436.98 442.92,438.40 444.30,439.58 445.46,440.18 446.40,440.17 447.12,439.57 447.62,438.37"/>
    </edge>
    <edge id=":d1_w2" function="walkingarea">
        <lane id=":d1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="438.40,442.92 436.98,444.33 436.40,445.92 436.57,447.91 438.37,447.62 439.57,447.12 440.17,446.40 440.18,445.46 439.58,444.30"/>
    </edge>
    <edge id=":e1_0" function="internal">
        <lane id=":e1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="325.20,210.40 324.85,207.95 323.80,206.20 323.60,206.08"/>
    </edge>
    <edge id=":e1_1" function="internal">
        <lane id=":e1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="325.20,210.40 325.20,189.60"/>
        <lane id=":e1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="328.40,210.40 328.40,189.60"/>
    </edge>
    <edge id=":e1_9" function="internal">
        <lane id=":e1_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="323.60,206.08 322.05,205.15 319.60,204.80"/>
    </edge>
    <edge id=":e1_3" function="internal">
        <lane id=":e1_3_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="334.80,189.60 334.80,210.40"/>
        <lane id=":e1_3_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="331.60,189.60 331.60,210.40"/>
    </edge>
    <edge id=":e1_5" function="internal">
        <lane id=":e1_5_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="331.60,189.60 330.89,194.56"/>
    </edge>
    <edge id=":e1_10" function="internal">
        <lane id=":e1_10_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="330.89,194.56 330.85,194.85 328.60,198.60 324.85,200.85 319.60,201.60"/>
    </edge>
    <edge id=":e1_6" function="internal">
        <lane id=":e1_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="319.60,195.20 322.05,194.85 323.80,193.80 323.92,193.60"/>
        <lane id=":e1_6_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="319.60,198.40 323.45,197.85 326.20,196.20 327.76,193.60"/>
    </edge>
    <edge id=":e1_8" function="internal">
        <lane id=":e1_8_0" index="0" disallow="pedestrian" speed="9.26" length="15.31" width="3.20" shape="319.60,198.40 324.85,199.15 328.60,201.40 330.85,205.15 331.03,206.40"/>
    </edge>
    <edge id=":e1_11" function="internal">
        <lane id=":e1_11_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="323.92,193.60 324.85,192.05 325.20,189.60"/>
        <lane id=":e1_11_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="327.76,193.60 327.85,193.45 328.40,189.60"/>
    </edge>
    <edge id=":e1_12" function="internal">
        <lane id=":e1_12_0" index="0" disallow="pedestrian" speed="9.26" length="4.04" width="3.20" shape="331.03,206.40 331.60,210.40"/>
    </edge>
    <edge id=":e1_c0" function="crossing" crossingEdges="e1_five five_e1">
        <lane id=":e1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="336.40,208.40 323.60,208.40" outlineShape="336.40,210.40 323.60,210.40 319.60,206.40 319.60,208.40 321.60,210.40 323.60,210.40 319.60,206.40 336.40,206.40"/>
    </edge>
    <edge id=":e1_c1" function="crossing" crossingEdges="e1_se se_e1">
        <lane id=":e1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="323.60,191.60 336.40,191.60" outlineShape="323.60,189.60 336.40,189.60 336.40,193.60 319.60,193.60 320.82,193.49 321.82,193.16 322.60,192.60 323.16,191.82 323.49,190.82"/>
    </edge>
    <edge id=":e1_c2" function="crossing" crossingEdges="e1_rE rE_e1">
        <lane id=":e1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="321.60,206.40 321.60,193.60" outlineShape="319.60,206.50 319.60,193.50 323.60,189.60 321.60,189.60 319.60,191.60 319.60,193.60 323.60,189.60 323.60,210.40 323.49,209.18 323.16,208.18 322.60,207.40 321.82,206.84 320.82,206.51"/>
    </edge>
    <edge id=":e1_w0" function="walkingarea">
        <lane id=":e1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="319.60,206.40 319.60,208.40 321.60,210.40 323.60,210.40 323.49,209.18 323.16,208.18 322.60,207.40 321.82,206.84 320.82,206.51"/>
    </edge>
    <edge id=":e1_w1" function="walkingarea">
        <lane id=":e1_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="336.40,206.40 336.40,210.40 338.40,210.40 338.40,189.60 336.40,189.60 336.40,193.60"/>
    </edge>
    <edge id=":e1_w2" function="walkingarea">
        <lane id=":e1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="323.60,189.60 321.60,189.60 319.60,191.60 319.60,193.60 320.82,193.49 321.82,193.16 322.60,192.60 323.16,191.82 323.49,190.82"/>
    </edge>
    <edge id=":five_0" function="internal">
        <lane id=":five_0_0" index="0" disallow="pedestrian" speed="8.20" length="10.89" width="3.20" shape="328.40,344.55 327.85,340.29 326.20,337.24 323.60,335.51"/>
    </edge>
    <edge id=":five_1" function="internal">
        <lane id=":five_1_0" index="0" disallow="pedestrian" speed="12.50" length="25.08" width="3.20" shape="328.40,344.55 327.90,338.21 326.80,333.04 325.70,327.40 325.20,319.60"/>
        <lane id=":five_1_1" index="1" disallow="pedestrian" speed="12.50" length="25.08" width="3.20" shape="328.40,344.55 328.40,319.60"/>
    </edge>
    <edge id=":five_3" function="internal">
        <lane id=":five_3_0" index="0" disallow="pedestrian" speed="10.67" length="7.79" width="3.20" shape="328.40,344.55 329.41,337.49 329.75,336.93"/>
    </edge>
    <edge id=":five_4" function="internal">
        <lane id=":five_4_0" index="0" disallow="pedestrian" speed="8.02" length="8.24" width="3.20" shape="328.40,344.55 329.21,337.31 329.78,336.55"/>
    </edge>
    <edge id=":five_22" function="internal">
        <lane id=":five_22_0" index="0" disallow="pedestrian" speed="8.20" length="4.08" width="3.20" shape="323.60,335.51 323.45,335.41 319.60,334.80"/>
    </edge>
    <edge id=":five_23" function="internal">
        <lane id=":five_23_0" index="0" disallow="pedestrian" speed="10.67" length="18.26" width="3.20" shape="329.75,336.93 332.44,332.44 337.49,329.41 344.55,328.40"/>
    </edge>
    <edge id=":five_24" function="internal">
        <lane id=":five_24_0" index="0" disallow="pedestrian" speed="8.02" length="14.57" width="3.20" shape="329.78,336.55 331.66,334.00 335.73,334.61 341.42,339.16"/>
    </edge>
    <edge id=":five_5" function="internal">
        <lane id=":five_5_0" index="0" disallow="pedestrian" speed="6.26" length="1.39" width="3.20" shape="339.16,341.42 338.07,340.55"/>
    </edge>
    <edge id=":five_6" function="internal">
        <lane id=":five_6_0" index="0" disallow="pedestrian" speed="12.50" length="17.16" width="3.20" shape="339.16,341.42 335.45,338.53 330.96,336.46 325.67,335.21 323.60,335.07"/>
    </edge>
    <edge id=":five_7" function="internal">
        <lane id=":five_7_0" index="0" disallow="pedestrian" speed="12.50" length="20.91" width="3.20" shape="339.16,341.42 334.45,336.02 331.09,330.59 329.07,325.11 328.89,323.60"/>
    </edge>
    <edge id=":five_8" function="internal">
        <lane id=":five_8_0" index="0" disallow="pedestrian" speed="8.02" length="18.78" width="3.20" shape="339.16,341.42 334.61,335.73 334.00,331.66 337.31,329.21 340.55,328.85"/>
    </edge>
    <edge id=":five_25" function="internal">
        <lane id=":five_25_0" index="0" disallow="pedestrian" speed="6.26" length="11.85" width="3.20" shape="338.07,340.55 335.85,338.78 333.49,338.43 332.07,340.35 331.60,344.55"/>
    </edge>
    <edge id=":five_26" function="internal">
        <lane id=":five_26_0" index="0" disallow="pedestrian" speed="12.50" length="4.01" width="3.20" shape="323.60,335.07 319.60,334.80"/>
    </edge>
    <edge id=":five_27" function="internal">
        <lane id=":five_27_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" width="3.20" shape="328.89,323.60 328.40,319.60"/>
    </edge>
    <edge id=":five_28" function="internal">
        <lane id=":five_28_0" index="0" disallow="pedestrian" speed="8.02" length="4.03" width="3.20" shape="340.55,328.85 344.55,328.40"/>
    </edge>
    <edge id=":five_9" function="internal">
        <lane id=":five_9_0" index="0" disallow="pedestrian" speed="6.26" length="1.39" width="3.20" shape="344.55,331.60 343.17,331.76"/>
    </edge>
    <edge id=":five_10" function="internal">
        <lane id=":five_10_0" index="0" disallow="pedestrian" speed="9.60" length="16.85" width="3.20" shape="344.55,331.60 338.89,332.41 334.84,334.84 332.41,338.89 332.17,340.55"/>
    </edge>
    <edge id=":five_11" function="internal">
        <lane id=":five_11_0" index="0" disallow="pedestrian" speed="12.50" length="25.08" width="3.20" shape="344.55,331.60 338.21,332.10 333.04,333.20 327.40,334.30 319.60,334.80"/>
        <lane id=":five_11_1" index="1" disallow="pedestrian" speed="12.50" length="25.08" width="3.20" shape="344.55,331.60 319.60,331.60"/>
    </edge>
    <edge id=":five_13" function="internal">
        <lane id=":five_13_0" index="0" disallow="pedestrian" speed="10.01" length="9.49" width="3.20" shape="344.55,331.60 337.49,330.85 335.31,329.88"/>
    </edge>
    <edge id=":five_29" function="internal">
        <lane id=":five_29_0" index="0" disallow="pedestrian" speed="6.26" length="11.85" width="3.20" shape="343.17,331.76 340.35,332.07 338.43,333.49 338.78,335.85 341.42,339.16"/>
    </edge>
    <edge id=":five_30" function="internal">
        <lane id=":five_30_0" index="0" disallow="pedestrian" speed="9.60" length="4.04" width="3.20" shape="332.17,340.55 331.60,344.55"/>
    </edge>
    <edge id=":five_31" function="internal">
        <lane id=":five_31_0" index="0" disallow="pedestrian" speed="10.01" length="13.31" width="3.20" shape="335.31,329.88 332.44,328.60 329.41,324.85 328.40,319.60"/>
    </edge>
    <edge id=":five_14" function="internal">
        <lane id=":five_14_0" index="0" disallow="pedestrian" speed="8.20" length="10.94" width="3.20" shape="334.80,319.60 335.41,323.45 337.24,326.20 340.29,327.85 340.55,327.88"/>
    </edge>
    <edge id=":five_15" function="internal">
        <lane id=":five_15_0" index="0" disallow="pedestrian" speed="12.50" length="17.14" width="3.20" shape="334.80,319.60 335.21,325.67 336.46,330.96 338.53,335.45 338.94,335.99"/>
    </edge>
    <edge id=":five_16" function="internal">
        <lane id=":five_16_0" index="0" disallow="pedestrian" speed="12.50" length="25.21" width="3.20" shape="334.80,319.60 334.30,327.40 333.20,333.04 332.10,338.21 331.60,344.55"/>
    </edge>
    <edge id=":five_17" function="internal">
        <lane id=":five_17_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="331.60,319.60 330.89,324.56"/>
    </edge>
    <edge id=":five_32" function="internal">
        <lane id=":five_32_0" index="0" disallow="pedestrian" speed="8.20" length="4.03" width="3.20" shape="340.55,327.88 344.55,328.40"/>
    </edge>
    <edge id=":five_33" function="internal">
        <lane id=":five_33_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" width="3.20" shape="338.94,335.99 341.42,339.16"/>
    </edge>
    <edge id=":five_34" function="internal">
        <lane id=":five_34_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="330.89,324.56 330.85,324.85 328.60,328.60 324.85,330.85 319.60,331.60"/>
    </edge>
    <edge id=":five_18" function="internal">
        <lane id=":five_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="319.60,325.20 322.05,324.85 323.80,323.80 323.92,323.60"/>
    </edge>
    <edge id=":five_19" function="internal">
        <lane id=":five_19_0" index="0" disallow="pedestrian" speed="12.50" length="25.21" width="3.20" shape="319.60,325.20 327.40,325.70 333.04,326.80 338.21,327.90 344.55,328.40"/>
    </edge>
    <edge id=":five_20" function="internal">
        <lane id=":five_20_0" index="0" disallow="pedestrian" speed="12.50" length="5.55" width="3.20" shape="319.60,328.40 325.11,329.07"/>
    </edge>
    <edge id=":five_21" function="internal">
        <lane id=":five_21_0" index="0" disallow="pedestrian" speed="10.01" length="3.79" width="3.20" shape="319.60,328.40 323.32,329.12"/>
    </edge>
    <edge id=":five_35" function="internal">
        <lane id=":five_35_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="323.92,323.60 324.85,322.05 325.20,319.60"/>
    </edge>
    <edge id=":five_36" function="internal">
        <lane id=":five_36_0" index="0" disallow="pedestrian" speed="12.50" length="19.39" width="3.20" shape="325.11,329.07 330.59,331.09 336.02,334.45 341.42,339.16"/>
    </edge>
    <edge id=":five_37" function="internal">
        <lane id=":five_37_0" index="0" disallow="pedestrian" speed="10.01" length="19.01" width="3.20" shape="323.32,329.12 324.85,329.41 328.60,332.44 330.85,337.49 331.60,344.55"/>
    </edge>
    <edge id=":five_c0" function="crossing" crossingEdges="five_y1 y1_five">
        <lane id=":five_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="333.20,342.55 326.80,342.55" outlineShape="333.20,344.55 326.80,344.55 326.60,342.06 326.16,340.55 326.80,340.55 333.20,340.55 335.20,340.63 334.41,340.64 333.74,341.30 333.33,342.60"/>
    </edge>
    <edge id=":five_c1" function="crossing" crossingEdges="five_d1 d1_five">
        <lane id=":five_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="341.14,336.61 336.61,341.14" outlineShape="342.62,337.96 337.96,342.62 336.55,341.27 335.35,340.63 334.41,340.64 333.84,341.20 335.20,339.73 339.73,335.20 341.20,333.84 340.64,334.41 340.63,335.35 341.27,336.55"/>
    </edge>
    <edge id=":five_c2" function="crossing" crossingEdges="five_x1 x1_five">
        <lane id=":five_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="342.55,326.80 342.55,333.20" outlineShape="344.55,326.80 344.55,333.20 342.60,333.33 341.30,333.74 340.64,334.41 340.63,335.20 340.55,333.20 340.55,326.80 340.55,326.16 342.06,326.60"/>
    </edge>
    <edge id=":five_c3" function="crossing" crossingEdges="five_e1 e1_five">
        <lane id=":five_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="323.60,321.60 336.40,321.60" outlineShape="323.60,319.60 336.40,319.60 336.63,321.80 337.31,323.60 319.60,323.60 320.82,323.49 321.82,323.16 322.60,322.60 323.16,321.82 323.49,320.82"/>
    </edge>
    <edge id=":five_c4" function="crossing" crossingEdges="five_n1 n1_five">
        <lane id=":five_c4_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="321.60,336.40 321.60,323.60" outlineShape="319.60,336.40 319.60,323.60 323.60,319.60 321.60,319.60 319.60,321.60 319.60,323.60 323.60,319.60 323.60,337.31 321.80,336.63"/>
    </edge>
    <edge id=":five_w0" function="walkingarea">
        <lane id=":five_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.67" width="4.00" shape="319.60,336.40 319.60,338.40 324.80,344.55 326.80,344.55 326.60,342.06 326.00,340.02 325.00,338.44 323.60,337.31 321.80,336.63"/>
    </edge>
    <edge id=":five_w1" function="walkingarea">
        <lane id=":five_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="333.20,344.55 335.20,344.55 336.61,343.97 338.03,342.55 336.55,341.27 335.35,340.63 334.41,340.64 333.74,341.30 333.33,342.60"/>
    </edge>
    <edge id=":five_w2" function="walkingarea">
        <lane id=":five_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="342.55,338.03 343.97,336.61 344.55,335.20 344.55,333.20 342.60,333.33 341.30,333.74 340.64,334.41 340.63,335.35 341.27,336.55"/>
    </edge>
    <edge id=":five_w3" function="walkingarea">
        <lane id=":five_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.67" width="4.00" shape="344.55,326.80 344.55,324.80 338.40,319.60 336.40,319.60 336.63,321.80 337.31,323.60 338.44,325.00 340.02,326.00 342.06,326.60"/>
    </edge>
    <edge id=":five_w4" function="walkingarea">
        <lane id=":five_w4_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="323.60,319.60 321.60,319.60 319.60,321.60 319.60,323.60 320.82,323.49 321.82,323.16 322.60,322.60 323.16,321.82 323.49,320.82"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="210.40,334.80 189.60,334.80"/>
        <lane id=":n1_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="210.40,331.60 189.60,331.60"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" disallow="pedestrian" speed="9.26" length="19.35" width="3.20" shape="210.40,331.60 205.15,330.85 201.40,328.60 199.15,324.85 198.40,319.60"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="204.80,319.60 205.15,322.05 206.20,323.80 206.40,323.92"/>
        <lane id=":n1_3_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="201.60,319.60 202.15,323.45 203.80,326.20 206.40,327.76"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" disallow="pedestrian" speed="9.26" length="19.35" width="3.20" shape="201.60,319.60 200.85,324.85 198.60,328.60 194.85,330.85 189.60,331.60"/>
    </edge>
    <edge id=":n1_10" function="internal">
        <lane id=":n1_10_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="206.40,323.92 207.95,324.85 210.40,325.20"/>
        <lane id=":n1_10_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="206.40,327.76 206.55,327.85 210.40,328.40"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="189.60,325.20 192.05,324.85 193.80,323.80 194.85,322.05 195.20,319.60"/>
        <lane id=":n1_6_1" index="1" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="189.60,328.40 193.45,327.85 196.20,326.20 197.85,323.45 198.40,319.60"/>
    </edge>
    <edge id=":n1_8" function="internal">
        <lane id=":n1_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.96" width="3.20" shape="189.60,328.40 195.81,327.90 200.00,326.80 204.19,325.70 210.40,325.20"/>
        <lane id=":n1_8_1" index="1" disallow="pedestrian" speed="13.89" length="20.96" width="3.20" shape="189.60,328.40 210.40,328.40"/>
    </edge>
    <edge id=":n1_c0" function="crossing" crossingEdges="n1_five five_n1">
        <lane id=":n1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="208.40,323.60 208.40,336.40" outlineShape="210.40,323.60 210.40,336.40 206.40,336.40 206.40,319.60 206.51,320.82 206.84,321.82 207.40,322.60 208.18,323.16 209.18,323.49"/>
    </edge>
    <edge id=":n1_c1" function="crossing" crossingEdges="n1_rN rN_n1">
        <lane id=":n1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="193.60,321.60 206.40,321.60" outlineShape="193.50,319.60 206.50,319.60 210.40,323.60 210.40,321.60 208.40,319.60 206.40,319.60 210.40,323.60 189.60,323.60 190.82,323.49 191.82,323.16 192.60,322.60 193.16,321.82 193.49,320.82"/>
    </edge>
    <edge id=":n1_c2" function="crossing" crossingEdges="n1_nw nw_n1">
        <lane id=":n1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="191.60,336.40 191.60,323.60" outlineShape="189.60,336.40 189.60,323.60 193.60,319.60 191.60,319.60 189.60,321.60 189.60,323.60 193.60,319.60 193.60,336.40"/>
    </edge>
    <edge id=":n1_w0" function="walkingarea">
        <lane id=":n1_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="193.60,336.40 189.60,336.40 189.60,338.40 210.40,338.40 210.40,336.40 206.40,336.40"/>
    </edge>
    <edge id=":n1_w1" function="walkingarea">
        <lane id=":n1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="210.40,323.60 210.40,321.60 208.40,319.60 206.40,319.60 206.51,320.82 206.84,321.82 207.40,322.60 208.18,323.16 209.18,323.49"/>
    </edge>
    <edge id=":n1_w2" function="walkingarea">
        <lane id=":n1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="193.60,319.60 191.60,319.60 189.60,321.60 189.60,323.60 190.82,323.49 191.82,323.16 192.60,322.60 193.16,321.82 193.49,320.82"/>
    </edge>
    <edge id=":nw_0" function="internal">
        <lane id=":nw_0_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="78.40,334.80 72.62,333.98 68.50,331.50 66.03,327.38 65.20,321.60"/>
        <lane id=":nw_0_1" index="1" disallow="pedestrian" speed="8.49" length="16.13" width="3.20" shape="78.40,331.60 74.03,330.98 70.90,329.10 69.03,325.98 68.40,321.60"/>
    </edge>
    <edge id=":nw_2" function="internal">
        <lane id=":nw_2_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="74.80,321.60 75.03,323.18 75.70,324.30 76.82,324.97 78.40,325.20"/>
        <lane id=":nw_2_1" index="1" disallow="pedestrian" speed="7.10" length="6.77" width="3.20" shape="71.60,321.60 72.03,324.57 73.30,326.70 74.40,327.36"/>
    </edge>
    <edge id=":nw_4" function="internal">
        <lane id=":nw_4_0" index="0" disallow="pedestrian" speed="7.10" length="4.20" width="3.20" shape="74.40,327.36 75.42,327.98 78.40,328.40"/>
    </edge>
    <edge id=":nw_c0" function="crossing" crossingEdges="nw_n1 n1_nw">
        <lane id=":nw_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="76.40,323.60 76.40,336.40" outlineShape="78.40,323.60 78.40,336.40 74.40,338.04 78.40,338.40 78.40,336.40 74.40,336.40 74.40,323.60 76.40,321.60 76.46,322.21 76.62,322.71 76.90,323.10 77.29,323.38 77.79,323.54"/>
    </edge>
    <edge id=":nw_w0" function="walkingarea">
        <lane id=":nw_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.94" width="4.00" shape="63.60,321.60 61.60,321.60 62.07,326.73 63.47,330.93 65.80,334.20 69.07,336.53 73.27,337.93 78.40,338.40 78.40,336.40 73.88,335.99 70.18,334.76 67.30,332.70 65.24,329.82 64.01,326.12"/>
    </edge>
    <edge id=":nw_w1" function="walkingarea">
        <lane id=":nw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="78.40,323.60 78.40,321.60 76.40,321.60 76.46,322.21 76.62,322.71 76.90,323.10 77.29,323.38 77.79,323.54"/>
    </edge>
    <edge id=":rE_0" function="internal">
        <lane id=":rE_0_0" index="0" disallow="pedestrian" speed="7.49" length="8.21" width="3.20" shape="225.42,204.80 223.57,205.10 221.93,205.99 220.51,207.47 219.29,209.55"/>
    </edge>
    <edge id=":rE_1" function="internal">
        <lane id=":rE_1_0" index="0" disallow="pedestrian" speed="7.49" length="3.73" width="3.20" shape="219.29,190.45 220.51,192.53 221.42,193.48"/>
        <lane id=":rE_1_1" index="1" disallow="pedestrian" speed="8.33" length="4.57" width="3.20" shape="219.29,190.45 221.06,193.93 221.42,194.48"/>
    </edge>
    <edge id=":rE_3" function="internal">
        <lane id=":rE_3_0" index="0" disallow="pedestrian" speed="6.94" length="19.73" width="3.20" shape="219.29,190.45 220.96,195.22 221.51,200.00 220.96,204.78 219.29,209.55"/>
    </edge>
    <edge id=":rE_4" function="internal">
        <lane id=":rE_4_0" index="0" disallow="pedestrian" speed="7.49" length="4.48" width="3.20" shape="221.42,193.48 221.93,194.01 223.57,194.90 225.42,195.20"/>
        <lane id=":rE_4_1" index="1" disallow="pedestrian" speed="8.33" length="5.77" width="3.20" shape="221.42,194.48 222.68,196.41 224.13,197.90 225.42,198.40"/>
    </edge>
    <edge id=":rE_c0" function="crossing" crossingEdges="rE_e1 e1_rE">
        <lane id=":rE_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="223.42,193.60 223.42,206.40" outlineShape="225.42,193.50 225.42,206.50 224.49,206.51 223.62,206.83 222.80,207.36 222.06,208.10 221.42,208.98 221.42,191.02 222.06,191.90 222.80,192.64 223.62,193.17 224.49,193.49"/>
    </edge>
    <edge id=":rE_w0" function="walkingarea">
        <lane id=":rE_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="221.13,209.40 222.94,210.24 225.42,208.40 225.42,206.40 224.49,206.51 223.62,206.83 222.80,207.36 222.06,208.10 221.37,209.06"/>
    </edge>
    <edge id=":rE_w1" function="walkingarea">
        <lane id=":rE_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="225.42,193.60 225.42,191.60 222.94,189.76 221.13,190.60 221.37,190.94 222.06,191.90 222.80,192.64 223.62,193.17 224.49,193.49"/>
    </edge>
    <edge id=":rN_0" function="internal">
        <lane id=":rN_0_0" index="0" disallow="pedestrian" speed="7.49" length="8.21" width="3.20" shape="195.20,225.42 194.90,223.57 194.01,221.93 192.53,220.51 190.45,219.29"/>
    </edge>
    <edge id=":rN_1" function="internal">
        <lane id=":rN_1_0" index="0" disallow="pedestrian" speed="7.49" length="3.73" width="3.20" shape="209.55,219.29 207.47,220.51 206.52,221.42"/>
        <lane id=":rN_1_1" index="1" disallow="pedestrian" speed="8.33" length="4.57" width="3.20" shape="209.55,219.29 206.07,221.06 205.52,221.42"/>
    </edge>
    <edge id=":rN_3" function="internal">
        <lane id=":rN_3_0" index="0" disallow="pedestrian" speed="6.94" length="19.73" width="3.20" shape="209.55,219.29 204.78,220.96 200.00,221.51 195.22,220.96 190.45,219.29"/>
    </edge>
    <edge id=":rN_4" function="internal">
        <lane id=":rN_4_0" index="0" disallow="pedestrian" speed="7.49" length="4.48" width="3.20" shape="206.52,221.42 205.99,221.93 205.10,223.57 204.80,225.42"/>
        <lane id=":rN_4_1" index="1" disallow="pedestrian" speed="8.33" length="5.77" width="3.20" shape="205.52,221.42 203.59,222.68 202.10,224.13 201.60,225.42"/>
    </edge>
    <edge id=":rN_c0" function="crossing" crossingEdges="rN_n1 n1_rN">
        <lane id=":rN_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="206.40,223.42 193.60,223.42" outlineShape="206.50,225.42 193.50,225.42 193.49,224.49 193.17,223.62 192.64,222.80 191.90,222.06 191.02,221.42 208.98,221.42 208.10,222.06 207.36,222.80 206.83,223.62 206.51,224.49"/>
    </edge>
    <edge id=":rN_w0" function="walkingarea">
        <lane id=":rN_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="190.60,221.13 189.76,222.94 191.60,225.42 193.60,225.42 193.49,224.49 193.17,223.62 192.64,222.80 191.90,222.06 190.94,221.37"/>
    </edge>
    <edge id=":rN_w1" function="walkingarea">
        <lane id=":rN_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="206.40,225.42 208.40,225.42 210.24,222.94 209.40,221.13 209.06,221.37 208.10,222.06 207.36,222.80 206.83,223.62 206.51,224.49"/>
    </edge>
    <edge id=":rS_0" function="internal">
        <lane id=":rS_0_0" index="0" disallow="pedestrian" speed="7.49" length="8.21" width="3.20" shape="204.80,174.58 205.10,176.43 205.99,178.07 207.47,179.49 209.55,180.71"/>
    </edge>
    <edge id=":rS_1" function="internal">
        <lane id=":rS_1_0" index="0" disallow="pedestrian" speed="7.49" length="3.73" width="3.20" shape="190.45,180.71 192.53,179.49 193.48,178.58"/>
        <lane id=":rS_1_1" index="1" disallow="pedestrian" speed="8.33" length="4.57" width="3.20" shape="190.45,180.71 193.93,178.94 194.48,178.58"/>
    </edge>
    <edge id=":rS_3" function="internal">
        <lane id=":rS_3_0" index="0" disallow="pedestrian" speed="6.94" length="19.73" width="3.20" shape="190.45,180.71 195.22,179.04 200.00,178.49 204.78,179.04 209.55,180.71"/>
    </edge>
    <edge id=":rS_4" function="internal">
        <lane id=":rS_4_0" index="0" disallow="pedestrian" speed="7.49" length="4.48" width="3.20" shape="193.48,178.58 194.01,178.07 194.90,176.43 195.20,174.58"/>
        <lane id=":rS_4_1" index="1" disallow="pedestrian" speed="8.33" length="5.77" width="3.20" shape="194.48,178.58 196.41,177.32 197.90,175.87 198.40,174.58"/>
    </edge>
    <edge id=":rS_c0" function="crossing" crossingEdges="rS_s1 s1_rS">
        <lane id=":rS_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="193.60,176.58 206.40,176.58" outlineShape="193.50,174.58 206.50,174.58 206.51,175.51 206.83,176.38 207.36,177.20 208.10,177.94 208.98,178.58 191.02,178.58 191.90,177.94 192.64,177.20 193.17,176.38 193.49,175.51"/>
    </edge>
    <edge id=":rS_w0" function="walkingarea">
        <lane id=":rS_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="209.40,178.87 210.24,177.06 208.40,174.58 206.40,174.58 206.51,175.51 206.83,176.38 207.36,177.20 208.10,177.94 209.06,178.63"/>
    </edge>
    <edge id=":rS_w1" function="walkingarea">
        <lane id=":rS_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="193.60,174.58 191.60,174.58 189.76,177.06 190.60,178.87 190.94,178.63 191.90,177.94 192.64,177.20 193.17,176.38 193.49,175.51"/>
    </edge>
    <edge id=":rW_0" function="internal">
        <lane id=":rW_0_0" index="0" disallow="pedestrian" speed="7.49" length="3.73" width="3.20" shape="180.71,209.55 179.49,207.47 178.58,206.52"/>
        <lane id=":rW_0_1" index="1" disallow="pedestrian" speed="8.33" length="4.57" width="3.20" shape="180.71,209.55 178.94,206.07 178.58,205.52"/>
    </edge>
    <edge id=":rW_2" function="internal">
        <lane id=":rW_2_0" index="0" disallow="pedestrian" speed="6.94" length="19.73" width="3.20" shape="180.71,209.55 179.04,204.78 178.49,200.00 179.04,195.22 180.71,190.45"/>
    </edge>
    <edge id=":rW_4" function="internal">
        <lane id=":rW_4_0" index="0" disallow="pedestrian" speed="7.49" length="4.48" width="3.20" shape="178.58,206.52 178.07,205.99 176.43,205.10 174.58,204.80"/>
        <lane id=":rW_4_1" index="1" disallow="pedestrian" speed="8.33" length="5.77" width="3.20" shape="178.58,205.52 177.32,203.59 175.87,202.10 174.58,201.60"/>
    </edge>
    <edge id=":rW_3" function="internal">
        <lane id=":rW_3_0" index="0" disallow="pedestrian" speed="7.49" length="8.21" width="3.20" shape="174.58,195.20 176.43,194.90 178.07,194.01 179.49,192.53 180.71,190.45"/>
    </edge>
    <edge id=":rW_c0" function="crossing" crossingEdges="rW_w1 w1_rW">
        <lane id=":rW_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="176.58,206.40 176.58,193.60" outlineShape="174.58,206.50 174.58,193.50 175.51,193.49 176.38,193.17 177.20,192.64 177.94,191.90 178.58,191.02 178.58,208.98 177.94,208.10 177.20,207.36 176.38,206.83 175.51,206.51"/>
    </edge>
    <edge id=":rW_w0" function="walkingarea">
        <lane id=":rW_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="174.58,206.40 174.58,208.40 177.06,210.24 178.87,209.40 178.63,209.06 177.94,208.10 177.20,207.36 176.38,206.83 175.51,206.51"/>
    </edge>
    <edge id=":rW_w1" function="walkingarea">
        <lane id=":rW_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="178.87,190.60 177.06,189.76 174.58,191.60 174.58,193.60 175.51,193.49 176.38,193.17 177.20,192.64 177.94,191.90 178.63,190.94"/>
    </edge>
    <edge id=":s1_0" function="internal">
        <lane id=":s1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="195.20,80.40 194.85,77.95 193.80,76.20 193.60,76.08"/>
        <lane id=":s1_0_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="198.40,80.40 197.85,76.55 196.20,73.80 193.60,72.24"/>
    </edge>
    <edge id=":s1_2" function="internal">
        <lane id=":s1_2_0" index="0" disallow="pedestrian" speed="9.26" length="19.35" width="3.20" shape="198.40,80.40 199.15,75.15 201.40,71.40 205.15,69.15 210.40,68.40"/>
    </edge>
    <edge id=":s1_10" function="internal">
        <lane id=":s1_10_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="193.60,76.08 192.05,75.15 189.60,74.80"/>
        <lane id=":s1_10_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="193.60,72.24 193.45,72.15 189.60,71.60"/>
    </edge>
    <edge id=":s1_3" function="internal">
        <lane id=":s1_3_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="210.40,74.80 207.95,75.15 206.20,76.20 205.15,77.95 204.80,80.40"/>
        <lane id=":s1_3_1" index="1" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="210.40,71.60 206.55,72.15 203.80,73.80 202.15,76.55 201.60,80.40"/>
    </edge>
    <edge id=":s1_5" function="internal">
        <lane id=":s1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.96" width="3.20" shape="210.40,71.60 204.19,72.10 200.00,73.20 195.81,74.30 189.60,74.80"/>
        <lane id=":s1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.96" width="3.20" shape="210.40,71.60 189.60,71.60"/>
    </edge>
    <edge id=":s1_7" function="internal">
        <lane id=":s1_7_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="189.60,65.20 210.40,65.20"/>
        <lane id=":s1_7_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="189.60,68.40 210.40,68.40"/>
    </edge>
    <edge id=":s1_9" function="internal">
        <lane id=":s1_9_0" index="0" disallow="pedestrian" speed="9.26" length="19.35" width="3.20" shape="189.60,68.40 194.85,69.15 198.60,71.40 200.85,75.15 201.60,80.40"/>
    </edge>
    <edge id=":s1_c0" function="crossing" crossingEdges="s1_rS rS_s1">
        <lane id=":s1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="206.40,78.40 193.60,78.40" outlineShape="206.50,80.40 193.50,80.40 189.60,76.40 189.60,78.40 191.60,80.40 193.60,80.40 189.60,76.40 210.40,76.40 209.18,76.51 208.18,76.84 207.40,77.40 206.84,78.18 206.51,79.18"/>
    </edge>
    <edge id=":s1_c1" function="crossing" crossingEdges="s1_se se_s1">
        <lane id=":s1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="208.40,63.60 208.40,76.40" outlineShape="210.40,63.60 210.40,76.50 209.18,76.51 208.18,76.84 207.40,77.40 206.84,78.18 206.73,78.51 206.40,76.40 206.40,63.60"/>
    </edge>
    <edge id=":s1_c2" function="crossing" crossingEdges="s1_sw sw_s1">
        <lane id=":s1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="191.60,76.40 191.60,63.60" outlineShape="189.60,76.50 189.60,63.60 193.60,61.60 189.60,61.60 189.60,63.60 193.60,63.60 193.60,76.40 193.27,78.51 193.16,78.18 192.60,77.40 191.82,76.84 190.82,76.51"/>
    </edge>
    <edge id=":s1_w0" function="walkingarea">
        <lane id=":s1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="189.60,76.40 189.60,78.40 191.60,80.40 193.60,80.40 193.49,79.18 193.16,78.18 192.60,77.40 191.82,76.84 190.82,76.51"/>
    </edge>
    <edge id=":s1_w1" function="walkingarea">
        <lane id=":s1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="206.40,80.40 208.40,80.40 210.40,78.40 210.40,76.40 209.18,76.51 208.18,76.84 207.40,77.40 206.84,78.18 206.51,79.18"/>
    </edge>
    <edge id=":s1_w2" function="walkingarea">
        <lane id=":s1_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="206.40,63.60 210.40,63.60 210.40,61.60 189.60,61.60 189.60,63.60 193.60,63.60"/>
    </edge>
    <edge id=":se_0" function="internal">
        <lane id=":se_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="325.20,78.40 324.98,76.83 324.30,75.70 323.17,75.02 321.60,74.80"/>
        <lane id=":se_0_1" index="1" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="328.40,78.40 327.98,75.42 326.70,73.30 324.57,72.03 321.60,71.60"/>
    </edge>
    <edge id=":se_2" function="internal">
        <lane id=":se_2_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="321.60,65.20 327.38,66.03 331.50,68.50 333.98,72.62 334.80,78.40"/>
        <lane id=":se_2_1" index="1" disallow="pedestrian" speed="8.49" length="16.13" width="3.20" shape="321.60,68.40 325.98,69.03 329.10,70.90 330.98,74.03 331.60,78.40"/>
    </edge>
    <edge id=":se_c0" function="crossing" crossingEdges="se_e1 e1_se">
        <lane id=":se_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="336.40,76.40 323.60,76.40" outlineShape="336.40,78.40 323.60,78.40 321.60,76.40 321.60,78.40 323.55,78.40 323.60,74.40 336.40,74.40 338.04,74.40 337.93,73.27 336.53,69.07 334.20,65.80 330.93,63.47 326.73,62.07 321.60,61.60 321.60,63.60 326.12,64.01 329.82,65.24 332.70,67.30 334.76,70.18 335.99,73.88"/>
    </edge>
    <edge id=":se_w0" function="walkingarea">
        <lane id=":se_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="321.60,76.40 321.60,78.40 323.60,78.40 323.54,77.79 323.38,77.29 323.10,76.90 322.71,76.62 322.21,76.46"/>
    </edge>
    <edge id=":se_w1" function="walkingarea">
        <lane id=":se_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.94" width="4.00" shape="336.40,78.40 338.40,78.40 337.93,73.27 336.53,69.07 334.20,65.80 330.93,63.47 326.73,62.07 321.60,61.60 321.60,63.60 326.12,64.01 329.82,65.24 332.70,67.30 334.76,70.18 335.99,73.88"/>
    </edge>
    <edge id=":sw_0" function="internal">
        <lane id=":sw_0_0" index="0" disallow="pedestrian" speed="9.69" length="21.29" width="3.20" shape="65.20,78.40 66.03,72.63 68.50,68.50 72.62,66.03 78.40,65.20"/>
        <lane id=":sw_0_1" index="1" disallow="pedestrian" speed="8.49" length="16.13" width="3.20" shape="68.40,78.40 69.03,74.03 70.90,70.90 74.03,69.03 78.40,68.40"/>
    </edge>
    <edge id=":sw_2" function="internal">
        <lane id=":sw_2_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="78.40,74.80 76.83,75.03 75.70,75.70 75.02,76.82 74.80,78.40"/>
        <lane id=":sw_2_1" index="1" disallow="pedestrian" speed="7.10" length="6.77" width="3.20" shape="78.40,71.60 75.42,72.03 73.30,73.30 72.64,74.40"/>
    </edge>
    <edge id=":sw_4" function="internal">
        <lane id=":sw_4_0" index="0" disallow="pedestrian" speed="7.10" length="4.20" width="3.20" shape="72.64,74.40 72.03,75.42 71.60,78.40"/>
    </edge>
    <edge id=":sw_c0" function="crossing" crossingEdges="sw_w1 w1_sw">
        <lane id=":sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="76.40,76.40 63.60,76.40" outlineShape="76.50,78.40 63.60,78.40 61.96,74.40 61.60,78.40 63.60,78.40 63.60,74.40 76.40,74.40 78.40,76.40 77.79,76.46 77.29,76.62 76.90,76.90 76.62,77.29 76.46,77.79"/>
    </edge>
    <edge id=":sw_w0" function="walkingarea">
        <lane id=":sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.94" width="4.00" shape="78.40,63.60 78.40,61.60 73.27,62.07 69.07,63.47 65.80,65.80 63.47,69.07 62.07,73.27 61.60,78.40 63.60,78.40 64.01,73.88 65.24,70.18 67.30,67.30 70.18,65.24 73.88,64.01"/>
    </edge>
    <edge id=":sw_w1" function="walkingarea">
        <lane id=":sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="76.40,78.40 78.40,78.40 78.40,76.40 77.79,76.46 77.29,76.62 76.90,76.90 76.62,77.29 76.46,77.79"/>
    </edge>
    <edge id=":w1_0" function="internal">
        <lane id=":w1_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="65.20,210.40 65.20,189.60"/>
        <lane id=":w1_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="68.40,210.40 68.40,189.60"/>
    </edge>
    <edge id=":w1_2" function="internal">
        <lane id=":w1_2_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="68.40,210.40 69.11,205.44"/>
    </edge>
    <edge id=":w1_9" function="internal">
        <lane id=":w1_9_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="69.11,205.44 69.15,205.15 71.40,201.40 75.15,199.15 80.40,198.40"/>
    </edge>
    <edge id=":w1_3" function="internal">
        <lane id=":w1_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="80.40,204.80 77.95,205.15 76.20,206.20 76.08,206.40"/>
        <lane id=":w1_3_1" index="1" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="80.40,201.60 76.55,202.15 73.80,203.80 72.24,206.40"/>
    </edge>
    <edge id=":w1_5" function="internal">
        <lane id=":w1_5_0" index="0" disallow="pedestrian" speed="9.26" length="15.31" width="3.20" shape="80.40,201.60 75.15,200.85 71.40,198.60 69.15,194.85 68.97,193.60"/>
    </edge>
    <edge id=":w1_10" function="internal">
        <lane id=":w1_10_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="76.08,206.40 75.15,207.95 74.80,210.40"/>
        <lane id=":w1_10_1" index="1" disallow="pedestrian" speed="8.00" length="4.06" width="3.20" shape="72.24,206.40 72.15,206.55 71.60,210.40"/>
    </edge>
    <edge id=":w1_11" function="internal">
        <lane id=":w1_11_0" index="0" disallow="pedestrian" speed="9.26" length="4.04" width="3.20" shape="68.97,193.60 68.40,189.60"/>
    </edge>
    <edge id=":w1_6" function="internal">
        <lane id=":w1_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="74.80,189.60 75.15,192.05 76.20,193.80 76.40,193.92"/>
    </edge>
    <edge id=":w1_7" function="internal">
        <lane id=":w1_7_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="74.80,189.60 74.80,210.40"/>
        <lane id=":w1_7_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="71.60,189.60 71.60,210.40"/>
    </edge>
    <edge id=":w1_12" function="internal">
        <lane id=":w1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="76.40,193.92 77.95,194.85 80.40,195.20"/>
    </edge>
    <edge id=":w1_c0" function="crossing" crossingEdges="w1_nw nw_w1">
        <lane id=":w1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="76.40,208.40 63.60,208.40" outlineShape="76.50,210.40 63.60,210.40 61.60,206.40 61.60,210.40 63.60,210.40 63.60,206.40 76.40,206.40 78.51,206.73 78.18,206.84 77.40,207.40 76.84,208.18 76.51,209.18"/>
    </edge>
    <edge id=":w1_c1" function="crossing" crossingEdges="w1_rW rW_w1">
        <lane id=":w1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="78.40,193.60 78.40,206.40" outlineShape="80.40,193.50 80.40,206.50 76.40,210.40 78.40,210.40 80.40,208.40 80.40,206.40 76.40,210.40 76.40,189.60 76.51,190.82 76.84,191.82 77.40,192.60 78.18,193.16 79.18,193.49"/>
    </edge>
    <edge id=":w1_c2" function="crossing" crossingEdges="w1_sw sw_w1">
        <lane id=":w1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="63.60,191.60 76.40,191.60" outlineShape="63.60,189.60 76.50,189.60 76.51,190.82 76.84,191.82 77.40,192.60 78.18,193.16 78.51,193.27 76.40,193.60 63.60,193.60"/>
    </edge>
    <edge id=":w1_w0" function="walkingarea">
        <lane id=":w1_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="63.60,193.60 63.60,189.60 61.60,189.60 61.60,210.40 63.60,210.40 63.60,206.40"/>
    </edge>
    <edge id=":w1_w1" function="walkingarea">
        <lane id=":w1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="76.40,210.40 78.40,210.40 80.40,208.40 80.40,206.40 79.18,206.51 78.18,206.84 77.40,207.40 76.84,208.18 76.51,209.18"/>
    </edge>
    <edge id=":w1_w2" function="walkingarea">
        <lane id=":w1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="80.40,193.60 80.40,191.60 78.40,189.60 76.40,189.60 76.51,190.82 76.84,191.82 77.40,192.60 78.18,193.16 79.18,193.49"/>
    </edge>
    <edge id=":x1_0" function="internal">
        <lane id=":x1_0_0" index="0" disallow="pedestrian" speed="7.10" length="11.64" width="3.20" shape="454.35,328.40 457.54,328.86 459.74,330.24 460.93,332.54 461.13,335.76"/>
    </edge>
    <edge id=":x1_1" function="internal">
        <lane id=":x1_1_0" index="0" disallow="pedestrian" speed="5.36" length="6.16" width="3.20" shape="457.94,335.50 457.83,333.79 457.20,332.57 456.04,331.84 454.35,331.60"/>
    </edge>
    <edge id=":x1_c0" function="crossing" crossingEdges="x1_five five_x1">
        <lane id=":x1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="456.35,333.20 456.35,326.80" outlineShape="454.35,333.20 454.35,326.80 458.35,325.31 457.78,325.11 454.35,324.80 454.35,326.80 458.35,326.80 458.35,333.20 456.34,335.22 456.34,334.70 456.20,334.16 455.93,333.74 455.54,333.44 455.01,333.26"/>
    </edge>
    <edge id=":x1_w0" function="walkingarea">
        <lane id=":x1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.28" width="4.00" shape="462.72,335.90 464.71,336.06 464.69,332.62 463.98,329.81 462.59,327.62 460.52,326.05 457.78,325.11 454.35,324.80 454.35,326.80 457.12,327.05 459.34,327.81 461.01,329.07 462.13,330.84 462.70,333.12"/>
    </edge>
    <edge id=":x1_w1" function="walkingarea">
        <lane id=":x1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.01" width="4.00" shape="454.35,333.20 454.35,335.20 456.34,335.37 456.34,334.70 456.20,334.16 455.93,333.74 455.54,333.44 455.01,333.26"/>
    </edge>
    <edge id=":y1_0" function="internal">
        <lane id=":y1_0_0" index="0" disallow="pedestrian" speed="7.10" length="11.64" width="3.20" shape="335.76,461.13 332.54,460.93 330.24,459.74 328.86,457.54 328.40,454.35"/>
    </edge>
    <edge id=":y1_1" function="internal">
        <lane id=":y1_1_0" index="0" disallow="pedestrian" speed="5.36" length="6.16" width="3.20" shape="331.60,454.35 331.84,456.04 332.57,457.20 333.79,457.83 335.50,457.94"/>
    </edge>
    <edge id=":y1_c0" function="crossing" crossingEdges="y1_d1 d1_y1">
        <lane id=":y1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="333.37,456.51 333.90,462.89" outlineShape="335.37,456.34 335.90,462.72 332.04,464.54 332.62,464.69 336.06,464.71 335.90,462.72 331.91,463.05 331.38,456.67 333.21,454.50 333.26,455.01 333.44,455.54 333.74,455.93 334.16,456.20 334.70,456.34"/>
    </edge>
    <edge id=":y1_w0" function="walkingarea">
        <lane id=":y1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.28" width="4.00" shape="326.80,454.35 324.80,454.35 325.11,457.78 326.05,460.52 327.62,462.59 329.81,463.98 332.62,464.69 336.06,464.71 335.90,462.72 333.12,462.70 330.84,462.13 329.07,461.01 327.81,459.34 327.05,457.12"/>
    </edge>
    <edge id=":y1_w1" function="walkingarea">
        <lane id=":y1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.01" width="4.00" shape="335.37,456.34 335.20,454.35 333.20,454.35 333.26,455.01 333.44,455.54 333.74,455.93 334.16,456.20 334.70,456.34"/>
    </edge>

    <edge id="d1_five" from="d1" to="five" priority="1">
        <lane id="d1_five_0" index="0" allow="pedestrian" speed="11.11" length="141.94" width="2.00" shape="437.69,443.63 337.32,343.26"/>
        <lane id="d1_five_1" index="1" disallow="pedestrian" speed="11.11" length="141.94" width="3.20" shape="439.53,441.79 339.16,341.42"/>
    </edge>
    <edge id="d1_x1" from="d1" to="x1" priority="1">
        <lane id="d1_x1_0" index="0" allow="pedestrian" speed="11.11" length="101.55" width="2.00" shape="446.91,436.49 455.35,335.28"/>
        <lane id="d1_x1_1" index="1" disallow="pedestrian" speed="11.11" length="101.55" width="3.20" shape="449.50,436.70 457.94,335.50"/>
    </edge>
    <edge id="d1_y1" from="d1" to="y1" priority="1">
        <lane id="d1_y1_0" index="0" allow="pedestrian" speed="11.11" length="101.55" width="2.00" shape="437.18,455.28 335.98,463.72"/>
        <lane id="d1_y1_1" index="1" disallow="pedestrian" speed="11.11" length="101.55" width="3.20" shape="436.97,452.69 335.76,461.13"/>
    </edge>
    <edge id="e1_five" from="e1" to="five" priority="2">
        <lane id="e1_five_0" index="0" allow="pedestrian" speed="13.89" length="109.20" width="2.00" shape="337.40,210.40 337.40,319.60"/>
        <lane id="e1_five_1" index="1" disallow="pedestrian" speed="13.89" length="109.20" width="3.20" shape="334.80,210.40 334.80,319.60"/>
        <lane id="e1_five_2" index="2" disallow="pedestrian" speed="13.89" length="109.20" width="3.20" shape="331.60,210.40 331.60,319.60"/>
    </edge>
    <edge id="e1_rE" from="e1" to="rE" priority="3">
        <lane id="e1_rE_0" index="0" allow="pedestrian" speed="13.89" length="94.18" width="2.00" shape="319.60,207.40 225.42,207.40"/>
        <lane id="e1_rE_1" index="1" disallow="pedestrian" speed="13.89" length="94.18" width="3.20" shape="319.60,204.80 225.42,204.80"/>
        <lane id="e1_rE_2" index="2" disallow="pedestrian" speed="13.89" length="94.18" width="3.20" shape="319.60,201.60 225.42,201.60"/>
    </edge>
    <edge id="e1_se" from="e1" to="se" priority="2">
        <lane id="e1_se_0" index="0" allow="pedestrian" speed="13.89" length="111.20" width="2.00" shape="322.60,189.60 322.60,78.40"/>
        <lane id="e1_se_1" index="1" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="325.20,189.60 325.20,78.40"/>
        <lane id="e1_se_2" index="2" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="328.40,189.60 328.40,78.40"/>
    </edge>
    <edge id="five_d1" from="five" to="d1" priority="1">
        <lane id="five_d1_0" index="0" allow="pedestrian" speed="11.11" length="141.94" width="2.00" shape="343.26,337.32 443.63,437.69"/>
        <lane id="five_d1_1" index="1" disallow="pedestrian" speed="11.11" length="141.94" width="3.20" shape="341.42,339.16 441.79,439.53"/>
    </edge>
    <edge id="five_e1" from="five" to="e1" priority="2">
        <lane id="five_e1_0" index="0" allow="pedestrian" speed="13.89" length="109.20" width="2.00" shape="322.60,319.60 322.60,210.40"/>
        <lane id="five_e1_1" index="1" disallow="pedestrian" speed="13.89" length="109.20" width="3.20" shape="325.20,319.60 325.20,210.40"/>
        <lane id="five_e1_2" index="2" disallow="pedestrian" speed="13.89" length="109.20" width="3.20" shape="328.40,319.60 328.40,210.40"/>
    </edge>
    <edge id="five_n1" from="five" to="n1" priority="2">
        <lane id="five_n1_0" index="0" allow="pedestrian" speed="13.89" length="109.20" width="2.00" shape="319.60,337.40 210.40,337.40"/>
        <lane id="five_n1_1" index="1" disallow="pedestrian" speed="13.89" length="109.20" width="3.20" shape="319.60,334.80 210.40,334.80"/>
        <lane id="five_n1_2" index="2" disallow="pedestrian" speed="13.89" length="109.20" width="3.20" shape="319.60,331.60 210.40,331.60"/>
    </edge>
    <edge id="five_x1" from="five" to="x1" priority="1">
        <lane id="five_x1_0" index="0" allow="pedestrian" speed="11.11" length="109.79" width="2.00" shape="344.55,325.80 454.35,325.80"/>
        <lane id="five_x1_1" index="1" disallow="pedestrian" speed="11.11" length="109.79" width="3.20" shape="344.55,328.40 454.35,328.40"/>
    </edge>
    <edge id="five_y1" from="five" to="y1" priority="1">
        <lane id="five_y1_0" index="0" allow="pedestrian" speed="11.11" length="109.79" width="2.00" shape="334.20,344.55 334.20,454.35"/>
        <lane id="five_y1_1" index="1" disallow="pedestrian" speed="11.11" length="109.79" width="3.20" shape="331.60,344.55 331.60,454.35"/>
    </edge>
    <edge id="n1_five" from="n1" to="five" priority="2">
        <lane id="n1_five_0" index="0" allow="pedestrian" speed="13.89" length="109.20" width="2.00" shape="210.40,322.60 319.60,322.60"/>
        <lane id="n1_five_1" index="1" disallow="pedestrian" speed="13.89" length="109.20" width="3.20" shape="210.40,325.20 319.60,325.20"/>
        <lane id="n1_five_2" index="2" disallow="pedestrian" speed="13.89" length="109.20" width="3.20" shape="210.40,328.40 319.60,328.40"/>
    </edge>
    <edge id="n1_nw" from="n1" to="nw" priority="2">
        <lane id="n1_nw_0" index="0" allow="pedestrian" speed="13.89" length="111.20" width="2.00" shape="189.60,337.40 78.40,337.40"/>
        <lane id="n1_nw_1" index="1" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="189.60,334.80 78.40,334.80"/>
        <lane id="n1_nw_2" index="2" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="189.60,331.60 78.40,331.60"/>
    </edge>
    <edge id="n1_rN" from="n1" to="rN" priority="3">
        <lane id="n1_rN_0" index="0" allow="pedestrian" speed="13.89" length="94.18" width="2.00" shape="192.60,319.60 192.60,225.42"/>
        <lane id="n1_rN_1" index="1" disallow="pedestrian" speed="13.89" length="94.18" width="3.20" shape="195.20,319.60 195.20,225.42"/>
        <lane id="n1_rN_2" index="2" disallow="pedestrian" speed="13.89" length="94.18" width="3.20" shape="198.40,319.60 198.40,225.42"/>
    </edge>
    <edge id="nw_n1" from="nw" to="n1" priority="2">
        <lane id="nw_n1_0" index="0" allow="pedestrian" speed="13.89" length="111.20" width="2.00" shape="78.40,322.60 189.60,322.60"/>
        <lane id="nw_n1_1" index="1" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="78.40,325.20 189.60,325.20"/>
        <lane id="nw_n1_2" index="2" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="78.40,328.40 189.60,328.40"/>
    </edge>
    <edge id="nw_w1" from="nw" to="w1" priority="2">
        <lane id="nw_w1_0" index="0" allow="pedestrian" speed="13.89" length="111.20" width="2.00" shape="62.60,321.60 62.60,210.40"/>
        <lane id="nw_w1_1" index="1" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="65.20,321.60 65.20,210.40"/>
        <lane id="nw_w1_2" index="2" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="68.40,321.60 68.40,210.40"/>
    </edge>
    <edge id="rE_e1" from="rE" to="e1" priority="3">
        <lane id="rE_e1_0" index="0" allow="pedestrian" speed="13.89" length="94.18" width="2.00" shape="225.42,192.60 319.60,192.60"/>
        <lane id="rE_e1_1" index="1" disallow="pedestrian" speed="13.89" length="94.18" width="3.20" shape="225.42,195.20 319.60,195.20"/>
        <lane id="rE_e1_2" index="2" disallow="pedestrian" speed="13.89" length="94.18" width="3.20" shape="225.42,198.40 319.60,198.40"/>
    </edge>
    <edge id="rE_rN" from="rE" to="rN" priority="3" shape="220.00,200.00 219.70,203.47 218.79,206.84 217.32,210.00 215.32,212.86 212.86,215.32 210.00,217.32 206.84,218.79 203.47,219.70 200.00,220.00">
        <lane id="rE_rN_0" index="0" allow="pedestrian" speed="6.94" length="15.88" width="2.00" shape="222.03,209.82 220.97,212.11 218.55,215.57 215.57,218.55 212.11,220.97 209.82,222.03"/>
        <lane id="rE_rN_1" index="1" disallow="pedestrian" speed="6.94" length="15.88" width="3.20" shape="219.29,209.55 218.71,210.80 216.55,213.89 213.89,216.55 210.80,218.71 209.55,219.29"/>
    </edge>
    <edge id="rN_n1" from="rN" to="n1" priority="3">
        <lane id="rN_n1_0" index="0" allow="pedestrian" speed="13.89" length="94.18" width="2.00" shape="207.40,225.42 207.40,319.60"/>
        <lane id="rN_n1_1" index="1" disallow="pedestrian" speed="13.89" length="94.18" width="3.20" shape="204.80,225.42 204.80,319.60"/>
        <lane id="rN_n1_2" index="2" disallow="pedestrian" speed="13.89" length="94.18" width="3.20" shape="201.60,225.42 201.60,319.60"/>
    </edge>
    <edge id="rN_rW" from="rN" to="rW" priority="3" shape="200.00,220.00 196.53,219.70 193.16,218.79 190.00,217.32 187.14,215.32 184.68,212.86 182.68,210.00 181.21,206.84 180.30,203.47 180.00,200.00">
        <lane id="rN_rW_0" index="0" allow="pedestrian" speed="6.94" length="15.88" width="2.00" shape="190.18,222.03 187.89,220.97 184.43,218.55 181.45,215.57 179.03,212.11 177.97,209.82"/>
        <lane id="rN_rW_1" index="1" disallow="pedestrian" speed="6.94" length="15.88" width="3.20" shape="190.45,219.29 189.20,218.71 186.11,216.55 183.45,213.89 181.29,210.80 180.71,209.55"/>
    </edge>
    <edge id="rS_rE" from="rS" to="rE" priority="3" shape="200.00,180.00 203.47,180.30 206.84,181.21 210.00,182.68 212.86,184.68 215.32,187.14 217.32,190.00 218.79,193.16 219.70,196.53 220.00,200.00">
        <lane id="rS_rE_0" index="0" allow="pedestrian" speed="6.94" length="15.88" width="2.00" shape="209.82,177.97 212.11,179.03 215.57,181.45 218.55,184.43 220.97,187.89 222.03,190.18"/>
        <lane id="rS_rE_1" index="1" disallow="pedestrian" speed="6.94" length="15.88" width="3.20" shape="209.55,180.71 210.80,181.29 213.89,183.45 216.55,186.11 218.71,189.20 219.29,190.45"/>
    </edge>
    <edge id="rS_s1" from="rS" to="s1" priority="3">
        <lane id="rS_s1_0" index="0" allow="pedestrian" speed="13.89" length="94.18" width="2.00" shape="192.60,174.58 192.60,80.40"/>
        <lane id="rS_s1_1" index="1" disallow="pedestrian" speed="13.89" length="94.18" width="3.20" shape="195.20,174.58 195.20,80.40"/>
        <lane id="rS_s1_2" index="2" disallow="pedestrian" speed="13.89" length="94.18" width="3.20" shape="198.40,174.58 198.40,80.40"/>
    </edge>
    <edge id="rW_rS" from="rW" to="rS" priority="3" shape="180.00,200.00 180.30,196.53 181.21,193.16 182.68,190.00 184.68,187.14 187.14,184.68 190.00,182.68 193.16,181.21 196.53,180.30 200.00,180.00">
        <lane id="rW_rS_0" index="0" allow="pedestrian" speed="6.94" length="15.88" width="2.00" shape="177.97,190.18 179.03,187.89 181.45,184.43 184.43,181.45 187.89,179.03 190.18,177.97"/>
        <lane id="rW_rS_1" index="1" disallow="pedestrian" speed="6.94" length="15.88" width="3.20" shape="180.71,190.45 181.29,189.20 183.45,186.11 186.11,183.45 189.20,181.29 190.45,180.71"/>
    </edge>
    <edge id="rW_w1" from="rW" to="w1" priority="3">
        <lane id="rW_w1_0" index="0" allow="pedestrian" speed="13.89" length="94.18" width="2.00" shape="174.58,207.40 80.40,207.40"/>
        <lane id="rW_w1_1" index="1" disallow="pedestrian" speed="13.89" length="94.18" width="3.20" shape="174.58,204.80 80.40,204.80"/>
        <lane id="rW_w1_2" index="2" disallow="pedestrian" speed="13.89" length="94.18" width="3.20" shape="174.58,201.60 80.40,201.60"/>
    </edge>
    <edge id="s1_rS" from="s1" to="rS" priority="3">
        <lane id="s1_rS_0" index="0" allow="pedestrian" speed="13.89" length="94.18" width="2.00" shape="207.40,80.40 207.40,174.58"/>
        <lane id="s1_rS_1" index="1" disallow="pedestrian" speed="13.89" length="94.18" width="3.20" shape="204.80,80.40 204.80,174.58"/>
        <lane id="s1_rS_2" index="2" disallow="pedestrian" speed="13.89" length="94.18" width="3.20" shape="201.60,80.40 201.60,174.58"/>
    </edge>
    <edge id="s1_se" from="s1" to="se" priority="2">
        <lane id="s1_se_0" index="0" allow="pedestrian" speed="13.89" length="111.20" width="2.00" shape="210.40,62.60 321.60,62.60"/>
        <lane id="s1_se_1" index="1" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="210.40,65.20 321.60,65.20"/>
        <lane id="s1_se_2" index="2" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="210.40,68.40 321.60,68.40"/>
    </edge>
    <edge id="s1_sw" from="s1" to="sw" priority="2">
        <lane id="s1_sw_0" index="0" allow="pedestrian" speed="13.89" length="111.20" width="2.00" shape="189.60,77.40 78.40,77.40"/>
        <lane id="s1_sw_1" index="1" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="189.60,74.80 78.40,74.80"/>
        <lane id="s1_sw_2" index="2" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="189.60,71.60 78.40,71.60"/>
    </edge>
    <edge id="se_e1" from="se" to="e1" priority="2">
        <lane id="se_e1_0" index="0" allow="pedestrian" speed="13.89" length="111.20" width="2.00" shape="337.40,78.40 337.40,189.60"/>
        <lane id="se_e1_1" index="1" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="334.80,78.40 334.80,189.60"/>
        <lane id="se_e1_2" index="2" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="331.60,78.40 331.60,189.60"/>
    </edge>
    <edge id="se_s1" from="se" to="s1" priority="2">
        <lane id="se_s1_0" index="0" allow="pedestrian" speed="13.89" length="111.20" width="2.00" shape="321.60,77.40 210.40,77.40"/>
        <lane id="se_s1_1" index="1" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="321.60,74.80 210.40,74.80"/>
        <lane id="se_s1_2" index="2" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="321.60,71.60 210.40,71.60"/>
    </edge>
    <edge id="sw_s1" from="sw" to="s1" priority="2">
        <lane id="sw_s1_0" index="0" allow="pedestrian" speed="13.89" length="111.20" width="2.00" shape="78.40,62.60 189.60,62.60"/>
        <lane id="sw_s1_1" index="1" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="78.40,65.20 189.60,65.20"/>
        <lane id="sw_s1_2" index="2" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="78.40,68.40 189.60,68.40"/>
    </edge>
    <edge id="sw_w1" from="sw" to="w1" priority="2">
        <lane id="sw_w1_0" index="0" allow="pedestrian" speed="13.89" length="111.20" width="2.00" shape="77.40,78.40 77.40,189.60"/>
        <lane id="sw_w1_1" index="1" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="74.80,78.40 74.80,189.60"/>
        <lane id="sw_w1_2" index="2" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="71.60,78.40 71.60,189.60"/>
    </edge>
    <edge id="w1_nw" from="w1" to="nw" priority="2">
        <lane id="w1_nw_0" index="0" allow="pedestrian" speed="13.89" length="111.20" width="2.00" shape="77.40,210.40 77.40,321.60"/>
        <lane id="w1_nw_1" index="1" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="74.80,210.40 74.80,321.60"/>
        <lane id="w1_nw_2" index="2" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="71.60,210.40 71.60,321.60"/>
    </edge>
    <edge id="w1_rW" from="w1" to="rW" priority="3">
        <lane id="w1_rW_0" index="0" allow="pedestrian" speed="13.89" length="94.18" width="2.00" shape="80.40,192.60 174.58,192.60"/>
        <lane id="w1_rW_1" index="1" disallow="pedestrian" speed="13.89" length="94.18" width="3.20" shape="80.40,195.20 174.58,195.20"/>
        <lane id="w1_rW_2" index="2" disallow="pedestrian" speed="13.89" length="94.18" width="3.20" shape="80.40,198.40 174.58,198.40"/>
    </edge>
    <edge id="w1_sw" from="w1" to="sw" priority="2">
        <lane id="w1_sw_0" index="0" allow="pedestrian" speed="13.89" length="111.20" width="2.00" shape="62.60,189.60 62.60,78.40"/>
        <lane id="w1_sw_1" index="1" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="65.20,189.60 65.20,78.40"/>
        <lane id="w1_sw_2" index="2" disallow="pedestrian" speed="13.89" length="111.20" width="3.20" shape="68.40,189.60 68.40,78.40"/>
    </edge>
    <edge id="x1_d1" from="x1" to="d1" priority="1">
        <lane id="x1_d1_0" index="0" allow="pedestrian" speed="11.11" length="101.55" width="2.00" shape="463.72,335.98 455.28,437.18"/>
        <lane id="x1_d1_1" index="1" disallow="pedestrian" speed="11.11" length="101.55" width="3.20" shape="461.13,335.76 452.69,436.97"/>
    </edge>
    <edge id="x1_five" from="x1" to="five" priority="1">
        <lane id="x1_five_0" index="0" allow="pedestrian" speed="11.11" length="109.79" width="2.00" shape="454.35,334.20 344.55,334.20"/>
        <lane id="x1_five_1" index="1" disallow="pedestrian" speed="11.11" length="109.79" width="3.20" shape="454.35,331.60 344.55,331.60"/>
    </edge>
    <edge id="y1_d1" from="y1" to="d1" priority="1">
        <lane id="y1_d1_0" index="0" allow="pedestrian" speed="11.11" length="101.55" width="2.00" shape="335.28,455.35 436.49,446.91"/>
        <lane id="y1_d1_1" index="1" disallow="pedestrian" speed="11.11" length="101.55" width="3.20" shape="335.50,457.94 436.70,449.50"/>
    </edge>
    <edge id="y1_five" from="y1" to="five" priority="1">
        <lane id="y1_five_0" index="0" allow="pedestrian" speed="11.11" length="109.79" width="2.00" shape="325.80,454.35 325.80,344.55"/>
        <lane id="y1_five_1" index="1" disallow="pedestrian" speed="11.11" length="109.79" width="3.20" shape="328.40,454.35 328.40,344.55"/>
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
        <phase duration="12" state="gGGggrrrrrrrrrGGGgrrrrrrrrG"/>
        <phase duration="5"  state="gGGggrrrrrrrrrGGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyggrrrrrrrrryyygrrrrrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrrrrrGrrrrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrrrrrryrrrrrrrrr"/>
        <phase duration="13" state="rrrrrrrrrGGGGgrrrrgGggrrrGr"/>
        <phase duration="5"  state="rrrrrrrrrGGGGgrrrrgGggrrrrr"/>
        <phase duration="3"  state="rrrrrrrrryyyygrrrryyggrrrrr"/>
        <phase duration="6"  state="rrrrrrrrrrrrrGrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrryrrrrrryyrrrrr"/>
        <phase duration="13" state="rrrrrgGGgrrrrrrrrrrrrrGrGrr"/>
        <phase duration="5"  state="rrrrrgGGgrrrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyrrrrrrrrrrrrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrGGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="w1" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrrgGGrGr"/>
        <phase duration="5"  state="GGgrrrgGGrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="37" state="rrrgggrrrGrG"/>
        <phase duration="5"  state="rrrgggrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
    </tlLogic>

    <junction id="d1" type="priority" x="450.00" y="450.00" incLanes="x1_d1_0 x1_d1_1 five_d1_0 five_d1_1 y1_d1_0 y1_d1_1 :d1_w1_0 :d1_w2_0 :d1_w0_0" intLanes=":d1_0_0 :d1_6_0 :d1_2_0 :d1_3_0 :d1_7_0 :d1_8_0 :d1_c0_0 :d1_c1_0 :d1_c2_0" shape="456.28,437.27 445.92,436.40 445.67,437.35 445.44,437.54 445.14,437.55 444.77,437.36 444.33,436.98 436.98,444.33 437.55,445.14 437.54,445.44 437.35,445.67 436.97,445.83 436.40,445.92 437.27,456.28 442.67,455.34 447.18,453.52 450.79,450.79 453.52,447.18 455.34,442.67">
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
    <junction id="e1" type="traffic_light" x="330.00" y="200.00" incLanes="five_e1_0 five_e1_1 five_e1_2 se_e1_0 se_e1_1 se_e1_2 rE_e1_0 rE_e1_1 rE_e1_2 :e1_w1_0 :e1_w2_0 :e1_w0_0" intLanes=":e1_9_0 :e1_1_0 :e1_1_1 :e1_3_0 :e1_3_1 :e1_10_0 :e1_11_0 :e1_11_1 :e1_12_0 :e1_c0_0 :e1_c1_0 :e1_c2_0" shape="321.60,210.40 338.40,210.40 338.40,189.60 321.60,189.60 321.38,190.71 321.10,191.10 320.71,191.38 320.21,191.54 319.60,191.60 319.60,208.40 320.71,208.62 321.10,208.90 321.38,209.29 321.54,209.79">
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
    <junction id="five" type="traffic_light" x="330.00" y="330.00" incLanes="y1_five_0 y1_five_1 d1_five_0 d1_five_1 x1_five_0 x1_five_1 e1_five_0 e1_five_1 e1_five_2 n1_five_0 n1_five_1 n1_five_2 :five_w1_0 :five_w2_0 :five_w3_0 :five_w4_0 :five_w0_0" intLanes=":five_22_0 :five_1_0 :five_1_1 :five_23_0 :five_24_0 :five_25_0 :five_26_0 :five_27_0 :five_28_0 :five_29_0 :five_30_0 :five_11_0 :five_11_1 :five_31_0 :five_32_0 :five_33_0 :five_16_0 :five_34_0 :five_35_0 :five_19_0 :five_36_0 :five_37_0 :five_c0_0 :five_c1_0 :five_c2_0 :five_c3_0 :five_c4_0" shape="324.80,344.55 335.20,344.55 335.36,343.60 335.55,343.41 335.83,343.40 336.18,343.59 336.61,343.97 343.97,336.61 343.40,335.83 343.41,335.55 343.60,335.36 343.98,335.24 344.55,335.20 344.55,324.80 341.14,324.22 339.94,323.50 339.08,322.49 338.57,321.19 338.40,319.60 321.60,319.60 321.38,320.71 321.10,321.10 320.71,321.38 320.21,321.54 319.60,321.60 319.60,338.40 322.49,339.08 323.50,339.94 324.22,341.14 324.66,342.67">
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
    <junction id="n1" type="priority" x="200.00" y="330.00" incLanes="five_n1_0 five_n1_1 five_n1_2 rN_n1_0 rN_n1_1 rN_n1_2 nw_n1_0 nw_n1_1 nw_n1_2 :n1_w1_0 :n1_w2_0 :n1_w0_0" intLanes=":n1_0_0 :n1_0_1 :n1_2_0 :n1_10_0 :n1_10_1 :n1_5_0 :n1_6_0 :n1_6_1 :n1_8_0 :n1_8_1 :n1_c0_0 :n1_c1_0 :n1_c2_0" shape="210.40,338.40 210.40,321.60 209.29,321.38 208.90,321.10 208.62,320.71 208.46,320.21 208.40,319.60 191.60,319.60 191.38,320.71 191.10,321.10 190.71,321.38 190.21,321.54 189.60,321.60 189.60,338.40">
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
    <junction id="nw" type="priority" x="70.00" y="330.00" incLanes="n1_nw_0 n1_nw_1 n1_nw_2 w1_nw_0 w1_nw_1 w1_nw_2 :nw_w1_0" intLanes=":nw_0_0 :nw_0_1 :nw_2_0 :nw_4_0 :nw_c0_0" shape="78.40,338.40 78.40,321.60 61.60,321.60 62.07,326.73 63.47,330.93 65.80,334.20 69.07,336.53 73.27,337.93">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="rE" type="priority" x="220.00" y="200.00" incLanes="e1_rE_0 e1_rE_1 e1_rE_2 rS_rE_0 rS_rE_1 :rE_w1_0" intLanes=":rE_0_0 :rE_4_0 :rE_4_1 :rE_3_0 :rE_c0_0" shape="225.42,208.40 225.42,191.60 224.44,191.43 224.03,191.22 223.66,190.92 223.35,190.54 223.09,190.07 217.61,190.62 218.82,193.74 219.55,196.87 219.79,200.00 219.55,203.13 218.82,206.26 217.61,209.38 223.09,209.93 223.66,209.08 224.03,208.78 224.44,208.57 224.91,208.44">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00111" cont="0"/>
    </junction>
    <junction id="rN" type="priority" x="200.00" y="220.00" incLanes="n1_rN_0 n1_rN_1 n1_rN_2 rE_rN_0 rE_rN_1 :rN_w1_0" intLanes=":rN_0_0 :rN_4_0 :rN_4_1 :rN_3_0 :rN_c0_0" shape="191.60,225.42 208.40,225.42 208.57,224.44 208.78,224.03 209.08,223.66 209.46,223.35 209.93,223.09 209.38,217.61 206.26,218.82 203.13,219.55 200.00,219.79 196.87,219.55 193.74,218.82 190.62,217.61 190.07,223.09 190.92,223.66 191.22,224.03 191.43,224.44 191.56,224.91">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00111" cont="0"/>
    </junction>
    <junction id="rS" type="priority" x="200.00" y="180.00" incLanes="s1_rS_0 s1_rS_1 s1_rS_2 rW_rS_0 rW_rS_1 :rS_w1_0" intLanes=":rS_0_0 :rS_4_0 :rS_4_1 :rS_3_0 :rS_c0_0" shape="209.38,182.39 209.93,176.91 209.08,176.34 208.78,175.97 208.57,175.56 208.44,175.09 208.40,174.58 191.60,174.58 191.43,175.56 191.22,175.97 190.92,176.34 190.54,176.65 190.07,176.91 190.62,182.39 193.74,181.18 196.87,180.45 200.00,180.21 203.13,180.45 206.26,181.18">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00111" cont="0"/>
    </junction>
    <junction id="rW" type="priority" x="180.00" y="200.00" incLanes="rN_rW_0 rN_rW_1 w1_rW_0 w1_rW_1 w1_rW_2 :rW_w0_0" intLanes=":rW_4_0 :rW_4_1 :rW_2_0 :rW_3_0 :rW_c0_0" shape="176.91,209.93 182.39,209.38 181.18,206.26 180.45,203.13 180.21,200.00 180.45,196.87 181.18,193.74 182.39,190.62 176.91,190.07 176.34,190.92 175.97,191.22 175.56,191.43 175.09,191.56 174.58,191.60 174.58,208.40 175.56,208.57 175.97,208.78 176.34,209.08 176.65,209.46">
        <request index="0" response="10000" foes="10000" cont="1"/>
        <request index="1" response="10000" foes="10000" cont="1"/>
        <request index="2" response="00000" foes="01000" cont="0"/>
        <request index="3" response="10100" foes="10100" cont="0"/>
        <request index="4" response="00000" foes="01011" cont="0"/>
    </junction>
    <junction id="s1" type="priority" x="200.00" y="70.00" incLanes="rS_s1_0 rS_s1_1 rS_s1_2 se_s1_0 se_s1_1 se_s1_2 sw_s1_0 sw_s1_1 sw_s1_2 :s1_w1_0 :s1_w2_0 :s1_w0_0" intLanes=":s1_10_0 :s1_10_1 :s1_2_0 :s1_3_0 :s1_3_1 :s1_5_0 :s1_5_1 :s1_7_0 :s1_7_1 :s1_9_0 :s1_c0_0 :s1_c1_0 :s1_c2_0" shape="191.60,80.40 208.40,80.40 208.62,79.29 208.90,78.90 209.29,78.62 209.79,78.46 210.40,78.40 210.40,61.60 189.60,61.60 189.60,78.40 190.71,78.62 191.10,78.90 191.38,79.29 191.54,79.79">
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
    <junction id="se" type="priority" x="330.00" y="70.00" incLanes="e1_se_0 e1_se_1 e1_se_2 s1_se_0 s1_se_1 s1_se_2 :se_w1_0" intLanes=":se_0_0 :se_0_1 :se_2_0 :se_2_1 :se_c0_0" shape="321.60,78.40 338.40,78.40 337.93,73.27 336.53,69.07 334.20,65.80 330.93,63.47 326.73,62.07 321.60,61.60">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="sw" type="priority" x="70.00" y="70.00" incLanes="w1_sw_0 w1_sw_1 w1_sw_2 s1_sw_0 s1_sw_1 s1_sw_2 :sw_w1_0" intLanes=":sw_0_0 :sw_0_1 :sw_2_0 :sw_4_0 :sw_c0_0" shape="61.60,78.40 78.40,78.40 78.40,61.60 73.27,62.07 69.07,63.47 65.80,65.80 63.47,69.07 62.07,73.27">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="w1" type="traffic_light" x="70.00" y="200.00" incLanes="nw_w1_0 nw_w1_1 nw_w1_2 rW_w1_0 rW_w1_1 rW_w1_2 sw_w1_0 sw_w1_1 sw_w1_2 :w1_w1_0 :w1_w2_0 :w1_w0_0" intLanes=":w1_0_0 :w1_0_1 :w1_9_0 :w1_10_0 :w1_10_1 :w1_11_0 :w1_12_0 :w1_7_0 :w1_7_1 :w1_c0_0 :w1_c1_0 :w1_c2_0" shape="61.60,210.40 78.40,210.40 78.62,209.29 78.90,208.90 79.29,208.62 79.79,208.46 80.40,208.40 80.40,191.60 79.29,191.38 78.90,191.10 78.62,190.71 78.46,190.21 78.40,189.60 61.60,189.60">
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
    <junction id="x1" type="priority" x="460.00" y="330.00" incLanes="five_x1_0 five_x1_1 d1_x1_0 d1_x1_1 :x1_w1_0" intLanes=":x1_0_0 :x1_1_0 :x1_c0_0" shape="454.35,324.80 454.35,335.20 464.71,336.06 464.69,332.62 463.98,329.81 462.59,327.62 460.52,326.05 457.78,325.11">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="y1" type="priority" x="330.00" y="460.00" incLanes="d1_y1_0 d1_y1_1 five_y1_0 five_y1_1 :y1_w1_0" intLanes=":y1_0_0 :y1_1_0 :y1_c0_0" shape="336.06,464.71 335.20,454.35 324.80,454.35 325.11,457.78 326.05,460.52 327.62,462.59 329.81,463.98 332.62,464.69">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":d1_6_0" type="internal" x="449.08" y="446.06" incLanes=":d1_1_0 y1_d1_1" intLanes=":d1_3_0 :d1_4_0 :d1_5_0 :d1_c0_0 :d1_c1_0"/>
    <junction id=":d1_7_0" type="internal" x="441.96" y="445.01" incLanes=":d1_4_0" intLanes=":d1_1_0 :d1_c1_0 :d1_c2_0"/>
    <junction id=":d1_8_0" type="internal" x="448.62" y="440.64" incLanes=":d1_5_0" intLanes=":d1_1_0 :d1_2_0 :d1_3_0 :d1_c0_0 :d1_c2_0"/>
    <junction id=":e1_9_0" type="internal" x="323.60" y="206.08" incLanes=":e1_0_0" intLanes=":e1_c0_0 :e1_c2_0"/>
    <junction id=":e1_10_0" type="internal" x="330.89" y="194.56" incLanes=":e1_5_0 five_e1_1 five_e1_2" intLanes=":e1_1_0 :e1_1_1 :e1_8_0 :e1_c1_0 :e1_c2_0"/>
    <junction id=":e1_11_0" type="internal" x="323.92" y="193.60" incLanes=":e1_6_0" intLanes=":e1_1_0 :e1_1_1 :e1_c1_0 :e1_c2_0"/>
    <junction id=":e1_11_1" type="internal" x="327.76" y="193.60" incLanes=":e1_6_1" intLanes=":e1_1_0 :e1_1_1 :e1_c1_0 :e1_c2_0"/>
    <junction id=":e1_12_0" type="internal" x="331.03" y="206.40" incLanes=":e1_8_0" intLanes=":e1_1_0 :e1_1_1 :e1_3_0 :e1_3_1 :e1_5_0 :e1_c0_0 :e1_c2_0"/>
    <junction id=":five_22_0" type="internal" x="323.60" y="335.51" incLanes=":five_0_0" intLanes=":five_6_0 :five_11_0 :five_11_1 :five_17_0 :five_c0_0 :five_c4_0"/>
    <junction id=":five_23_0" type="internal" x="329.75" y="336.93" incLanes=":five_3_0 e1_five_1" intLanes=":five_6_0 :five_7_0 :five_8_0 :five_11_0 :five_11_1 :five_13_0 :five_14_0 :five_15_0 :five_16_0 :five_19_0 :five_20_0 :five_21_0 :five_c0_0 :five_c2_0"/>
    <junction id=":five_24_0" type="internal" x="329.78" y="336.55" incLanes=":five_4_0 e1_five_1" intLanes=":five_6_0 :five_7_0 :five_8_0 :five_9_0 :five_10_0 :five_15_0 :five_16_0 :five_20_0 :five_21_0 :five_c0_0 :five_c1_0"/>
    <junction id=":five_25_0" type="internal" x="338.07" y="340.55" incLanes=":five_5_0" intLanes=":five_10_0 :five_16_0 :five_21_0 :five_c0_0 :five_c1_0"/>
    <junction id=":five_26_0" type="internal" x="323.60" y="335.07" incLanes=":five_6_0" intLanes=":five_0_0 :five_1_0 :five_1_1 :five_3_0 :five_4_0 :five_10_0 :five_11_0 :five_11_1 :five_16_0 :five_17_0 :five_21_0 :five_c1_0 :five_c4_0"/>
    <junction id=":five_27_0" type="internal" x="328.89" y="323.60" incLanes=":five_7_0" intLanes=":five_1_0 :five_1_1 :five_3_0 :five_4_0 :five_10_0 :five_11_0 :five_11_1 :five_13_0 :five_16_0 :five_17_0 :five_18_0 :five_19_0 :five_20_0 :five_c1_0 :five_c3_0"/>
    <junction id=":five_28_0" type="internal" x="340.55" y="328.85" incLanes=":five_8_0" intLanes=":five_3_0 :five_4_0 :five_10_0 :five_11_0 :five_11_1 :five_13_0 :five_14_0 :five_15_0 :five_19_0 :five_20_0 :five_c1_0 :five_c2_0"/>
    <junction id=":five_29_0" type="internal" x="343.17" y="331.76" incLanes=":five_9_0" intLanes=":five_4_0 :five_15_0 :five_20_0 :five_c1_0 :five_c2_0"/>
    <junction id=":five_30_0" type="internal" x="332.17" y="340.55" incLanes=":five_10_0" intLanes=":five_4_0 :five_5_0 :five_6_0 :five_7_0 :five_8_0 :five_15_0 :five_16_0 :five_20_0 :five_21_0 :five_c0_0 :five_c2_0"/>
    <junction id=":five_31_0" type="internal" x="335.31" y="329.88" incLanes=":five_13_0 n1_five_1" intLanes=":five_1_0 :five_1_1 :five_3_0 :five_7_0 :five_8_0 :five_15_0 :five_16_0 :five_17_0 :five_18_0 :five_19_0 :five_c2_0 :five_c3_0"/>
    <junction id=":five_32_0" type="internal" x="340.55" y="327.88" incLanes=":five_14_0" intLanes=":five_3_0 :five_8_0 :five_19_0 :five_c2_0 :five_c3_0"/>
    <junction id=":five_33_0" type="internal" x="338.94" y="335.99" incLanes=":five_15_0" intLanes=":five_3_0 :five_4_0 :five_8_0 :five_9_0 :five_10_0 :five_11_0 :five_11_1 :five_13_0 :five_19_0 :five_20_0 :five_c1_0 :five_c3_0"/>
    <junction id=":five_34_0" type="internal" x="330.89" y="324.56" incLanes=":five_17_0 y1_five_1" intLanes=":five_0_0 :five_1_0 :five_1_1 :five_6_0 :five_7_0 :five_11_0 :five_11_1 :five_13_0 :five_19_0 :five_20_0 :five_21_0 :five_c3_0 :five_c4_0"/>
    <junction id=":five_35_0" type="internal" x="323.92" y="323.60" incLanes=":five_18_0" intLanes=":five_1_0 :five_1_1 :five_7_0 :five_13_0 :five_c3_0 :five_c4_0"/>
    <junction id=":five_36_0" type="internal" x="325.11" y="329.07" incLanes=":five_20_0 x1_five_1" intLanes=":five_1_0 :five_1_1 :five_3_0 :five_4_0 :five_7_0 :five_8_0 :five_9_0 :five_10_0 :five_11_0 :five_11_1 :five_15_0 :five_16_0 :five_17_0 :five_c1_0 :five_c4_0"/>
    <junction id=":five_37_0" type="internal" x="323.32" y="329.12" incLanes=":five_21_0 x1_five_1" intLanes=":five_1_0 :five_1_1 :five_3_0 :five_4_0 :five_5_0 :five_6_0 :five_10_0 :five_11_0 :five_11_1 :five_16_0 :five_17_0 :five_c0_0 :five_c4_0"/>
    <junction id=":n1_10_0" type="internal" x="206.40" y="323.92" incLanes=":n1_3_0" intLanes=":n1_8_0 :n1_8_1 :n1_c0_0 :n1_c1_0"/>
    <junction id=":n1_10_1" type="internal" x="206.40" y="327.76" incLanes=":n1_3_1" intLanes=":n1_8_0 :n1_8_1 :n1_c0_0 :n1_c1_0"/>
    <junction id=":nw_4_0" type="internal" x="74.40" y="327.36" incLanes=":nw_2_1" intLanes=":nw_c0_0"/>
    <junction id=":rE_4_0" type="internal" x="221.42" y="193.48" incLanes=":rE_1_0" intLanes=":rE_c0_0"/>
    <junction id=":rE_4_1" type="internal" x="221.42" y="194.48" incLanes=":rE_1_1" intLanes=":rE_c0_0"/>
    <junction id=":rN_4_0" type="internal" x="206.52" y="221.42" incLanes=":rN_1_0" intLanes=":rN_c0_0"/>
    <junction id=":rN_4_1" type="internal" x="205.52" y="221.42" incLanes=":rN_1_1" intLanes=":rN_c0_0"/>
    <junction id=":rS_4_0" type="internal" x="193.48" y="178.58" incLanes=":rS_1_0" intLanes=":rS_c0_0"/>
    <junction id=":rS_4_1" type="internal" x="194.48" y="178.58" incLanes=":rS_1_1" intLanes=":rS_c0_0"/>
    <junction id=":rW_4_0" type="internal" x="178.58" y="206.52" incLanes=":rW_0_0" intLanes=":rW_c0_0"/>
    <junction id=":rW_4_1" type="internal" x="178.58" y="205.52" incLanes=":rW_0_1" intLanes=":rW_c0_0"/>
    <junction id=":s1_10_0" type="internal" x="193.60" y="76.08" incLanes=":s1_0_0" intLanes=":s1_5_0 :s1_5_1 :s1_c0_0 :s1_c2_0"/>
    <junction id=":s1_10_1" type="internal" x="193.60" y="72.24" incLanes=":s1_0_1" intLanes=":s1_5_0 :s1_5_1 :s1_c0_0 :s1_c2_0"/>
    <junction id=":sw_4_0" type="internal" x="72.64" y="74.40" incLanes=":sw_2_1" intLanes=":sw_c0_0"/>
    <junction id=":w1_9_0" type="internal" x="69.11" y="205.44" incLanes=":w1_2_0 sw_w1_1 sw_w1_2" intLanes=":w1_5_0 :w1_7_0 :w1_7_1 :w1_c0_0 :w1_c1_0"/>
    <junction id=":w1_10_0" type="internal" x="76.08" y="206.40" incLanes=":w1_3_0" intLanes=":w1_7_0 :w1_7_1 :w1_c0_0 :w1_c1_0"/>
    <junction id=":w1_10_1" type="internal" x="72.24" y="206.40" incLanes=":w1_3_1" intLanes=":w1_7_0 :w1_7_1 :w1_c0_0 :w1_c1_0"/>
    <junction id=":w1_11_0" type="internal" x="68.97" y="193.60" incLanes=":w1_5_0" intLanes=":w1_0_0 :w1_0_1 :w1_2_0 :w1_7_0 :w1_7_1 :w1_c1_0 :w1_c2_0"/>
    <junction id=":w1_12_0" type="internal" x="76.40" y="193.92" incLanes=":w1_6_0" intLanes=":w1_c1_0 :w1_c2_0"/>

    <connection from="d1_five" to="five_y1" fromLane="1" toLane="1" via=":five_5_0" tl="five" linkIndex="5" dir="r" state="o"/>
    <connection from="d1_five" to="five_n1" fromLane="1" toLane="1" via=":five_6_0" tl="five" linkIndex="6" dir="R" state="o"/>
    <connection from="d1_five" to="five_e1" fromLane="1" toLane="2" via=":five_7_0" tl="five" linkIndex="7" dir="L" state="o"/>
    <connection from="d1_five" to="five_x1" fromLane="1" toLane="1" via=":five_8_0" tl="five" linkIndex="8" dir="l" state="o"/>
    <connection from="d1_x1" to="x1_five" fromLane="1" toLane="1" via=":x1_1_0" dir="r" state="m"/>
    <connection from="d1_y1" to="y1_five" fromLane="1" toLane="1" via=":y1_0_0" dir="l" state="M"/>
    <connection from="e1_five" to="five_x1" fromLane="1" toLane="1" via=":five_14_0" tl="five" linkIndex="14" dir="r" state="o"/>
    <connection from="e1_five" to="five_d1" fromLane="1" toLane="1" via=":five_15_0" tl="five" linkIndex="15" dir="R" state="o"/>
    <connection from="e1_five" to="five_y1" fromLane="1" toLane="1" via=":five_16_0" tl="five" linkIndex="16" dir="s" state="o"/>
    <connection from="e1_five" to="five_n1" fromLane="2" toLane="2" via=":five_17_0" tl="five" linkIndex="17" dir="l" state="o"/>
    <connection from="e1_rE" to="rE_rN" fromLane="1" toLane="1" via=":rE_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e1_se" to="se_s1" fromLane="1" toLane="1" via=":se_0_0" dir="r" state="M"/>
    <connection from="e1_se" to="se_s1" fromLane="2" toLane="2" via=":se_0_1" dir="r" state="M"/>
    <connection from="five_d1" to="d1_x1" fromLane="1" toLane="1" via=":d1_2_0" dir="r" state="m"/>
    <connection from="five_d1" to="d1_y1" fromLane="1" toLane="1" via=":d1_3_0" dir="l" state="m"/>
    <connection from="five_e1" to="e1_rE" fromLane="1" toLane="1" via=":e1_0_0" tl="e1" linkIndex="0" dir="r" state="o"/>
    <connection from="five_e1" to="e1_se" fromLane="1" toLane="1" via=":e1_1_0" tl="e1" linkIndex="1" dir="s" state="o"/>
    <connection from="five_e1" to="e1_se" fromLane="2" toLane="2" via=":e1_1_1" tl="e1" linkIndex="2" dir="s" state="o"/>
    <connection from="five_n1" to="n1_nw" fromLane="1" toLane="1" via=":n1_0_0" dir="s" state="m"/>
    <connection from="five_n1" to="n1_nw" fromLane="2" toLane="2" via=":n1_0_1" dir="s" state="m"/>
    <connection from="five_n1" to="n1_rN" fromLane="2" toLane="2" via=":n1_2_0" dir="l" state="m"/>
    <connection from="five_x1" to="x1_d1" fromLane="1" toLane="1" via=":x1_0_0" dir="l" state="M"/>
    <connection from="five_y1" to="y1_d1" fromLane="1" toLane="1" via=":y1_1_0" dir="r" state="m"/>
    <connection from="n1_five" to="five_e1" fromLane="1" toLane="1" via=":five_18_0" tl="five" linkIndex="18" dir="r" state="o"/>
    <connection from="n1_five" to="five_x1" fromLane="1" toLane="1" via=":five_19_0" tl="five" linkIndex="19" dir="s" state="o"/>
    <connection from="n1_five" to="five_d1" fromLane="2" toLane="1" via=":five_20_0" tl="five" linkIndex="20" dir="L" state="o"/>
    <connection from="n1_five" to="five_y1" fromLane="2" toLane="1" via=":five_21_0" tl="five" linkIndex="21" dir="l" state="o"/>
    <connection from="n1_nw" to="nw_w1" fromLane="1" toLane="1" via=":nw_0_0" dir="l" state="M"/>
    <connection from="n1_nw" to="nw_w1" fromLane="2" toLane="2" via=":nw_0_1" dir="l" state="M"/>
    <connection from="n1_rN" to="rN_rW" fromLane="1" toLane="1" via=":rN_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="nw_n1" to="n1_rN" fromLane="1" toLane="1" via=":n1_6_0" dir="r" state="m"/>
    <connection from="nw_n1" to="n1_rN" fromLane="2" toLane="2" via=":n1_6_1" dir="r" state="m"/>
    <connection from="nw_n1" to="n1_five" fromLane="2" toLane="1" via=":n1_8_0" dir="s" state="m"/>
    <connection from="nw_n1" to="n1_five" fromLane="2" toLane="2" via=":n1_8_1" dir="s" state="m"/>
    <connection from="nw_w1" to="w1_sw" fromLane="1" toLane="1" via=":w1_0_0" tl="w1" linkIndex="0" dir="s" state="o"/>
    <connection from="nw_w1" to="w1_sw" fromLane="2" toLane="2" via=":w1_0_1" tl="w1" linkIndex="1" dir="s" state="o"/>
    <connection from="nw_w1" to="w1_rW" fromLane="2" toLane="2" via=":w1_2_0" tl="w1" linkIndex="2" dir="l" state="o"/>
    <connection from="rE_e1" to="e1_se" fromLane="1" toLane="1" via=":e1_6_0" tl="e1" linkIndex="6" dir="r" state="o"/>
    <connection from="rE_e1" to="e1_se" fromLane="2" toLane="2" via=":e1_6_1" tl="e1" linkIndex="7" dir="r" state="o"/>
    <connection from="rE_e1" to="e1_five" fromLane="2" toLane="2" via=":e1_8_0" tl="e1" linkIndex="8" dir="l" state="o"/>
    <connection from="rE_rN" to="rN_n1" fromLane="1" toLane="1" via=":rN_1_0" dir="r" state="m"/>
    <connection from="rE_rN" to="rN_n1" fromLane="1" toLane="2" via=":rN_1_1" dir="r" state="m"/>
    <connection from="rE_rN" to="rN_rW" fromLane="1" toLane="1" via=":rN_3_0" dir="s" state="M"/>
    <connection from="rN_n1" to="n1_five" fromLane="1" toLane="1" via=":n1_3_0" dir="r" state="m"/>
    <connection from="rN_n1" to="n1_five" fromLane="2" toLane="2" via=":n1_3_1" dir="r" state="m"/>
    <connection from="rN_n1" to="n1_nw" fromLane="2" toLane="2" via=":n1_5_0" dir="l" state="m"/>
    <connection from="rN_rW" to="rW_w1" fromLane="1" toLane="1" via=":rW_0_0" dir="r" state="m"/>
    <connection from="rN_rW" to="rW_w1" fromLane="1" toLane="2" via=":rW_0_1" dir="r" state="m"/>
    <connection from="rN_rW" to="rW_rS" fromLane="1" toLane="1" via=":rW_2_0" dir="s" state="M"/>
    <connection from="rS_rE" to="rE_e1" fromLane="1" toLane="1" via=":rE_1_0" dir="r" state="m"/>
    <connection from="rS_rE" to="rE_e1" fromLane="1" toLane="2" via=":rE_1_1" dir="r" state="m"/>
    <connection from="rS_rE" to="rE_rN" fromLane="1" toLane="1" via=":rE_3_0" dir="s" state="M"/>
    <connection from="rS_s1" to="s1_sw" fromLane="1" toLane="1" via=":s1_0_0" dir="r" state="m"/>
    <connection from="rS_s1" to="s1_sw" fromLane="2" toLane="2" via=":s1_0_1" dir="r" state="m"/>
    <connection from="rS_s1" to="s1_se" fromLane="2" toLane="2" via=":s1_2_0" dir="l" state="m"/>
    <connection from="rW_rS" to="rS_s1" fromLane="1" toLane="1" via=":rS_1_0" dir="r" state="m"/>
    <connection from="rW_rS" to="rS_s1" fromLane="1" toLane="2" via=":rS_1_1" dir="r" state="m"/>
    <connection from="rW_rS" to="rS_rE" fromLane="1" toLane="1" via=":rS_3_0" dir="s" state="M"/>
    <connection from="rW_w1" to="w1_nw" fromLane="1" toLane="1" via=":w1_3_0" tl="w1" linkIndex="3" dir="r" state="o"/>
    <connection from="rW_w1" to="w1_nw" fromLane="2" toLane="2" via=":w1_3_1" tl="w1" linkIndex="4" dir="r" state="o"/>
    <connection from="rW_w1" to="w1_sw" fromLane="2" toLane="2" via=":w1_5_0" tl="w1" linkIndex="5" dir="l" state="o"/>
    <connection from="s1_rS" to="rS_rE" fromLane="1" toLane="1" via=":rS_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="s1_se" to="se_e1" fromLane="1" toLane="1" via=":se_2_0" dir="l" state="m"/>
    <connection from="s1_se" to="se_e1" fromLane="2" toLane="2" via=":se_2_1" dir="l" state="m"/>
    <connection from="s1_sw" to="sw_w1" fromLane="1" toLane="1" via=":sw_2_0" dir="r" state="m"/>
    <connection from="s1_sw" to="sw_w1" fromLane="2" toLane="2" via=":sw_2_1" dir="r" state="m"/>
    <connection from="se_e1" to="e1_five" fromLane="1" toLane="1" via=":e1_3_0" tl="e1" linkIndex="3" dir="s" state="o"/>
    <connection from="se_e1" to="e1_five" fromLane="2" toLane="2" via=":e1_3_1" tl="e1" linkIndex="4" dir="s" state="o"/>
    <connection from="se_e1" to="e1_rE" fromLane="2" toLane="2" via=":e1_5_0" tl="e1" linkIndex="5" dir="l" state="o"/>
    <connection from="se_s1" to="s1_rS" fromLane="1" toLane="1" via=":s1_3_0" dir="r" state="m"/>
    <connection from="se_s1" to="s1_rS" fromLane="2" toLane="2" via=":s1_3_1" dir="r" state="m"/>
    <connection from="se_s1" to="s1_sw" fromLane="2" toLane="1" via=":s1_5_0" dir="s" state="m"/>
    <connection from="se_s1" to="s1_sw" fromLane="2" toLane="2" via=":s1_5_1" dir="s" state="m"/>
    <connection from="sw_s1" to="s1_se" fromLane="1" toLane="1" via=":s1_7_0" dir="s" state="m"/>
    <connection from="sw_s1" to="s1_se" fromLane="2" toLane="2" via=":s1_7_1" dir="s" state="m"/>
    <connection from="sw_s1" to="s1_rS" fromLane="2" toLane="2" via=":s1_9_0" dir="l" state="m"/>
    <connection from="sw_w1" to="w1_rW" fromLane="1" toLane="1" via=":w1_6_0" tl="w1" linkIndex="6" dir="r" state="o"/>
    <connection from="sw_w1" to="w1_nw" fromLane="1" toLane="1" via=":w1_7_0" tl="w1" linkIndex="7" dir="s" state="o"/>
    <connection from="sw_w1" to="w1_nw" fromLane="2" toLane="2" via=":w1_7_1" tl="w1" linkIndex="8" dir="s" state="o"/>
    <connection from="w1_nw" to="nw_n1" fromLane="1" toLane="1" via=":nw_2_0" dir="r" state="m"/>
    <connection from="w1_nw" to="nw_n1" fromLane="2" toLane="2" via=":nw_2_1" dir="r" state="m"/>
    <connection from="w1_rW" to="rW_rS" fromLane="1" toLane="1" via=":rW_3_0" dir="r" state="m" visibility="9.00"/>
    <connection from="w1_sw" to="sw_s1" fromLane="1" toLane="1" via=":sw_0_0" dir="l" state="M"/>
    <connection from="w1_sw" to="sw_s1" fromLane="2" toLane="2" via=":sw_0_1" dir="l" state="M"/>
    <connection from="x1_d1" to="d1_y1" fromLane="1" toLane="1" via=":d1_0_0" dir="L" state="M"/>
    <connection from="x1_d1" to="d1_five" fromLane="1" toLane="1" via=":d1_1_0" dir="l" state="m"/>
    <connection from="x1_five" to="five_d1" fromLane="1" toLane="1" via=":five_9_0" tl="five" linkIndex="9" dir="r" state="o"/>
    <connection from="x1_five" to="five_y1" fromLane="1" toLane="1" via=":five_10_0" tl="five" linkIndex="10" dir="R" state="o"/>
    <connection from="x1_five" to="five_n1" fromLane="1" toLane="1" via=":five_11_0" tl="five" linkIndex="11" dir="s" state="o"/>
    <connection from="x1_five" to="five_n1" fromLane="1" toLane="2" via=":five_11_1" tl="five" linkIndex="12" dir="s" state="o"/>
    <connection from="x1_five" to="five_e1" fromLane="1" toLane="2" via=":five_13_0" tl="five" linkIndex="13" dir="l" state="o"/>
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
    <connection from=":nw_0" to="nw_w1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":nw_0" to="nw_w1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":nw_2" to="nw_n1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":nw_2" to="nw_n1" fromLane="1" toLane="2" via=":nw_4_0" dir="r" state="m"/>
    <connection from=":nw_4" to="nw_n1" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":rE_0" to="rE_rN" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rE_1" to="rE_e1" fromLane="0" toLane="1" via=":rE_4_0" dir="r" state="m"/>
    <connection from=":rE_4" to="rE_e1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rE_1" to="rE_e1" fromLane="1" toLane="2" via=":rE_4_1" dir="r" state="m"/>
    <connection from=":rE_4" to="rE_e1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":rE_3" to="rE_rN" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rN_0" to="rN_rW" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rN_1" to="rN_n1" fromLane="0" toLane="1" via=":rN_4_0" dir="r" state="m"/>
    <connection from=":rN_4" to="rN_n1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rN_1" to="rN_n1" fromLane="1" toLane="2" via=":rN_4_1" dir="r" state="m"/>
    <connection from=":rN_4" to="rN_n1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":rN_3" to="rN_rW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rS_0" to="rS_rE" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rS_1" to="rS_s1" fromLane="0" toLane="1" via=":rS_4_0" dir="r" state="m"/>
    <connection from=":rS_4" to="rS_s1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rS_1" to="rS_s1" fromLane="1" toLane="2" via=":rS_4_1" dir="r" state="m"/>
    <connection from=":rS_4" to="rS_s1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":rS_3" to="rS_rE" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rW_0" to="rW_w1" fromLane="0" toLane="1" via=":rW_4_0" dir="r" state="m"/>
    <connection from=":rW_4" to="rW_w1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rW_0" to="rW_w1" fromLane="1" toLane="2" via=":rW_4_1" dir="r" state="m"/>
    <connection from=":rW_4" to="rW_w1" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":rW_2" to="rW_rS" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rW_3" to="rW_rS" fromLane="0" toLane="1" dir="r" state="M"/>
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
    <connection from=":se_0" to="se_s1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":se_0" to="se_s1" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":se_2" to="se_e1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":se_2" to="se_e1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":sw_0" to="sw_s1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":sw_0" to="sw_s1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":sw_2" to="sw_w1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":sw_2" to="sw_w1" fromLane="1" toLane="2" via=":sw_4_0" dir="r" state="m"/>
    <connection from=":sw_4" to="sw_w1" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":w1_0" to="w1_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":w1_0" to="w1_sw" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":w1_2" to="w1_rW" fromLane="0" toLane="2" via=":w1_9_0" dir="l" state="m"/>
    <connection from=":w1_9" to="w1_rW" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":w1_3" to="w1_nw" fromLane="0" toLane="1" via=":w1_10_0" dir="r" state="m"/>
    <connection from=":w1_10" to="w1_nw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":w1_3" to="w1_nw" fromLane="1" toLane="2" via=":w1_10_1" dir="r" state="m"/>
    <connection from=":w1_10" to="w1_nw" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":w1_5" to="w1_sw" fromLane="0" toLane="2" via=":w1_11_0" dir="l" state="m"/>
    <connection from=":w1_11" to="w1_sw" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":w1_6" to="w1_rW" fromLane="0" toLane="1" via=":w1_12_0" dir="r" state="m"/>
    <connection from=":w1_12" to="w1_rW" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":w1_7" to="w1_nw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":w1_7" to="w1_nw" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":x1_0" to="x1_d1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":x1_1" to="x1_five" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":y1_0" to="y1_five" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":y1_1" to="y1_d1" fromLane="0" toLane="1" dir="r" state="M"/>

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
    <connection from=":nw_c0" to=":nw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_w0" to="nw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n1_nw" to=":nw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_w1" to=":nw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nw_w1" to="nw_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w1_nw" to=":nw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":rW_w0" to="rW_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rN_rW" to=":rW_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_w1" to="rW_rS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w1_rW" to=":rW_w1" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":se_w0" to="se_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e1_se" to=":se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_w1" to=":se_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":se_w1" to="se_e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1_se" to=":se_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_c0" to=":sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w0" to="sw_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w1_sw" to=":sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w1" to=":sw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sw_w1" to="sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1_sw" to=":sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_c0" to=":w1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_c1" to=":w1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_c2" to=":w1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_w0" to=":w1_c2" fromLane="0" toLane="0" tl="w1" linkIndex="11" dir="s" state="M"/>
    <connection from=":w1_w0" to="w1_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw_w1" to=":w1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_w1" to=":w1_c0" fromLane="0" toLane="0" tl="w1" linkIndex="9" dir="s" state="M"/>
    <connection from=":w1_w1" to="w1_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rW_w1" to=":w1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_w2" to=":w1_c1" fromLane="0" toLane="0" tl="w1" linkIndex="10" dir="s" state="M"/>
    <connection from=":w1_w2" to="w1_rW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sw_w1" to=":w1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1_c0" to=":x1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1_w0" to="x1_d1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="five_x1" to=":x1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1_w1" to=":x1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":x1_w1" to="x1_five" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d1_x1" to=":x1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":y1_c0" to=":y1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":y1_w0" to="y1_five" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d1_y1" to=":y1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":y1_w1" to=":y1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":y1_w1" to="y1_d1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="five_y1" to=":y1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="rE rN rS rW" edges="rE_rN rN_rW rS_rE rW_rS"/>

</net>
