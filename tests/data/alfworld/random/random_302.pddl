; task: find two tennisracket and put them in sidetable
(define (problem plan_random_302)
(:domain alfred)
(:objects
agent1 - agent
Potato - object
TennisRacket - object
PotatoType - otype
TennisRacketType - otype
ArmChairType - rtype
CabinetType - rtype
CoffeeMachineType - rtype
CounterTopType - rtype
DeskType - rtype
DrawerType - rtype
FridgeType - rtype
LaundryHamperType - rtype
SideTableType - rtype
SinkType - rtype
StoveBurnerType - rtype
ToiletPaperHangerType - rtype
TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
TennisRacket_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
StoveBurner_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CoffeeMachine_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
LaundryHamper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Sink_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_10_bar_2_bar_1_bar_45 - location
loc_bar_11_bar_2_bar_1_bar_45 - location
loc_bar_12_bar_2_bar_1_bar_45 - location
loc_bar_13_bar_2_bar_1_bar_45 - location
loc_bar_14_bar_2_bar_1_bar_45 - location
loc_bar_15_bar_0_bar_0_bar_30 - location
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
(canContain CounterTopType PotatoType)
(canContain CounterTopType TennisRacketType)
(canContain DeskType TennisRacketType)
(canContain FridgeType PotatoType)
(canContain SideTableType PotatoType)
(canContain SideTableType TennisRacketType)
(receptacleType Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SinkType)
(receptacleType StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 StoveBurnerType)
(receptacleType SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SideTableType)
(receptacleType Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(receptacleType Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CabinetType)
(receptacleType StoveBurner_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 StoveBurnerType)
(receptacleType ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletPaperHangerType)
(receptacleType CoffeeMachine_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CoffeeMachineType)
(receptacleType LaundryHamper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 LaundryHamperType)
(receptacleType Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(receptacleType ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ArmChairType)
(receptacleType Sink_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SinkType)
(receptacleType Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DeskType)
(receptacleType CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(receptacleType Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DrawerType)
(objectType TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TennisRacketType)
(objectType Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PotatoType)
(objectType TennisRacket_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TennisRacketType)
(openable Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(opened Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_15_bar_0_bar_0_bar_30)
(pickupable TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable TennisRacket_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle TennisRacket_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation StoveBurner_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(receptacleAtLocation ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(receptacleAtLocation CoffeeMachine_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
(receptacleAtLocation LaundryHamper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_9_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_10_bar_2_bar_1_bar_45)
(receptacleAtLocation ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_11_bar_2_bar_1_bar_45)
(receptacleAtLocation Sink_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_12_bar_2_bar_1_bar_45)
(receptacleAtLocation CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_13_bar_2_bar_1_bar_45)
(receptacleAtLocation Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_14_bar_2_bar_1_bar_45)
(objectAtLocation TennisRacket_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_13_bar_2_bar_1_bar_45)
(objectAtLocation Potato_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(objectAtLocation TennisRacket_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_11_bar_2_bar_1_bar_45)
)

                (:goal
                    (and
                        (exists (?r - receptacle)
                            (exists (?o1 - object)
                                (and
                                    (objectType ?o1 TennisRacketType)
                                    (receptacleType ?r SideTableType)
                                    (inReceptacle ?o1 ?r)
                                    (exists (?o2 - object)
                                        (and
                                            (not (= ?o1 ?o2))
                                            (objectType ?o2 TennisRacketType)
                                            (receptacleType ?r SideTableType)
                                            (inReceptacle ?o2 ?r)
                                        )
                                    )
                                )
                            )
                        )
                    )
                )
            )
            