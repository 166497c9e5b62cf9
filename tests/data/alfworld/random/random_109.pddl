; task: find three ladle and put them in coffeetable
(define (problem plan_random_109)
(:domain alfred)
(:objects
agent1 - agent
Bread - object
Ladle - object
Laptop - object
Statue - object
BreadType - otype
LadleType - otype
LaptopType - otype
StatueType - otype
ArmChairType - rtype
CoffeeTableType - rtype
CounterTopType - rtype
DresserType - rtype
HandTowelHolderType - rtype
OttomanType - rtype
SinkBasinType - rtype
TVStandType - rtype
ToiletPaperHangerType - rtype
Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Ladle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Laptop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Statue_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CoffeeTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin - receptacle
CounterTop_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
TVStand_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Ottoman_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_10_bar_0_bar_0_bar_30 - location
loc_bar_1_bar_2_bar_1_bar_45 - location
loc_bar_2_bar_2_bar_1_bar_45 - location
loc_bar_3_bar_2_bar_1_bar_45 - location
loc_bar_4_bar_2_bar_1_bar_45 - location
loc_bar_5_bar_2_bar_1_bar_45 - location
loc_bar_6_bar_2_bar_1_bar_45 - location
loc_bar_7_bar_2_bar_1_bar_45 - location
loc_bar_8_bar_2_bar_1_bar_45 - location
loc_bar_9_bar_2_bar_1_bar_45 - location
)
(:init
(= (total-cost) 0)
(canContain ArmChairType LaptopType)
(canContain CoffeeTableType BreadType)
(canContain CoffeeTableType LadleType)
(canContain CoffeeTableType LaptopType)
(canContain CoffeeTableType StatueType)
(canContain CounterTopType BreadType)
(canContain CounterTopType LadleType)
(canContain CounterTopType LaptopType)
(canContain CounterTopType StatueType)
(canContain DresserType LaptopType)
(canContain DresserType StatueType)
(canContain OttomanType LaptopType)
(canContain SinkBasinType LadleType)
(receptacleType HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 HandTowelHolderType)
(receptacleType CoffeeTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CoffeeTableType)
(receptacleType CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(receptacleType Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin SinkBasinType)
(receptacleType CounterTop_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(receptacleType ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ArmChairType)
(receptacleType Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DresserType)
(receptacleType ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletPaperHangerType)
(receptacleType TVStand_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TVStandType)
(receptacleType Ottoman_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 OttomanType)
(objectType Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BreadType)
(objectType Ladle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 LadleType)
(objectType Laptop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 LaptopType)
(objectType Statue_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 StatueType)
(atLocation agent1 loc_bar_10_bar_0_bar_0_bar_30)
(heatable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Ladle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Ladle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isSliced Ladle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Laptop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Statue_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTop_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Ladle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Laptop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TVStand_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Statue_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Ottoman_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation CoffeeTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation CounterTop_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(receptacleAtLocation Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(receptacleAtLocation ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation TVStand_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
(receptacleAtLocation Ottoman_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_9_bar_2_bar_1_bar_45)
(objectAtLocation Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(objectAtLocation Ladle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(objectAtLocation Laptop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
(objectAtLocation Statue_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_9_bar_2_bar_1_bar_45)
)

                (:goal
                    (and
                        (exists (?r - receptacle)
                            (exists (?o1 - object)
                                (and
                                    (objectType ?o1 LadleType)
                                    (receptacleType ?r CoffeeTableType)
                                    (inReceptacle ?o1 ?r)

                                    (exists (?o2 - object)
                                        (and
                                            (not (= ?o1 ?o2))
                                            (objectType ?o2 LadleType)
                                            ;(receptacleType ?r CoffeeTableType)
                                            (inReceptacle ?o2 ?r)
                                            (exists (?o3 - object)
                                                (and
                                                    (not (= ?o1 ?o3))
                                                    (not (= ?o2 ?o3))
                                                    (objectType ?o3 LadleType)
                                                    ;(receptacleType ?r CoffeeTableType)
                                                    (inReceptacle ?o3 ?r)
                                                )
                                            )
                                        )
                                    )
                                )
                            )
                        )
                    )
                )
            )
            