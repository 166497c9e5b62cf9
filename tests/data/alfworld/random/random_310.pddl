; task: find two candle and put them in cabinet
(define (problem plan_random_310)
(:domain alfred)
(:objects
agent1 - agent
Bread - object
Candle - object
DeskLamp - object
HousePlant - object
Spoon - object
TissueBox - object
BreadType - otype
CandleType - otype
DeskLampType - otype
HousePlantType - otype
SpoonType - otype
TissueBoxType - otype
CabinetType - rtype
FridgeType - rtype
SinkBasinType - rtype
HousePlant_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
TissueBox_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Spoon_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Candle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Candle_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin - receptacle
Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_1_bar_2_bar_1_bar_45 - location
loc_bar_2_bar_2_bar_1_bar_45 - location
loc_bar_3_bar_2_bar_1_bar_45 - location
loc_bar_4_bar_2_bar_1_bar_45 - location
loc_bar_5_bar_0_bar_0_bar_30 - location
)
(:init
(= (total-cost) 0)
(canContain CabinetType CandleType)
(canContain CabinetType TissueBoxType)
(canContain FridgeType BreadType)
(canContain SinkBasinType SpoonType)
(receptacleType Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(receptacleType Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CabinetType)
(receptacleType Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin SinkBasinType)
(receptacleType Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(objectType HousePlant_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 HousePlantType)
(objectType TissueBox_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TissueBoxType)
(objectType Spoon_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SpoonType)
(objectType Candle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CandleType)
(objectType DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DeskLampType)
(objectType Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BreadType)
(objectType Candle_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CandleType)
(openable Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_5_bar_0_bar_0_bar_30)
(pickupable HousePlant_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable TissueBox_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Spoon_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Spoon_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Candle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(toggleable DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Candle_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle HousePlant_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin)
(inReceptacle TissueBox_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin)
(inReceptacle Spoon_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin)
(inReceptacle Candle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin)
(inReceptacle Candle_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(objectAtLocation HousePlant_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation TissueBox_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation Spoon_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation Candle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(objectAtLocation DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(objectAtLocation Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation Candle_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
)

                (:goal
                    (and
                        (exists (?r - receptacle)
                            (exists (?o1 - object)
                                (and
                                    (objectType ?o1 CandleType)
                                    (receptacleType ?r CabinetType)
                                    (inReceptacle ?o1 ?r)
                                    (exists (?o2 - object)
                                        (and
                                            (not (= ?o1 ?o2))
                                            (objectType ?o2 CandleType)
                                            (receptacleType ?r CabinetType)
                                            (inReceptacle ?o2 ?r)
                                        )
                                    )
                                )
                            )
                        )
                    )
                )
            )
            