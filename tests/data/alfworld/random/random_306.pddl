; task: cool some bread and put it in fridge
(define (problem plan_random_306)
(:domain alfred)
(:objects
agent1 - agent
Bread - object
Egg - object
BreadType - otype
EggType - otype
CabinetType - rtype
CartType - rtype
CounterTopType - rtype
DeskType - rtype
DrawerType - rtype
FridgeType - rtype
HandTowelHolderType - rtype
MicrowaveType - rtype
ShelfType - rtype
SinkBasinType - rtype
ToasterType - rtype
Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CounterTop_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Cart_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CounterTop_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Toaster_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Microwave_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Shelf_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CounterTop_bar__plus_96_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin - receptacle
HandTowelHolder_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_10_bar_2_bar_1_bar_45 - location
loc_bar_11_bar_2_bar_1_bar_45 - location
loc_bar_12_bar_2_bar_1_bar_45 - location
loc_bar_13_bar_2_bar_1_bar_45 - location
loc_bar_14_bar_2_bar_1_bar_45 - location
loc_bar_15_bar_2_bar_1_bar_45 - location
loc_bar_16_bar_2_bar_1_bar_45 - location
loc_bar_17_bar_0_bar_0_bar_30 - location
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
(canContain CounterTopType BreadType)
(canContain CounterTopType EggType)
(canContain FridgeType BreadType)
(canContain FridgeType EggType)
(canContain MicrowaveType BreadType)
(canContain MicrowaveType EggType)
(canContain SinkBasinType EggType)
(receptacleType CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(receptacleType CounterTop_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(receptacleType Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MicrowaveType)
(receptacleType Cart_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CartType)
(receptacleType CounterTop_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(receptacleType Toaster_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToasterType)
(receptacleType Microwave_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MicrowaveType)
(receptacleType HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 HandTowelHolderType)
(receptacleType Shelf_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ShelfType)
(receptacleType CounterTop_bar__plus_96_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(receptacleType Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CabinetType)
(receptacleType Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DeskType)
(receptacleType Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DrawerType)
(receptacleType Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin SinkBasinType)
(receptacleType HandTowelHolder_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 HandTowelHolderType)
(receptacleType Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(objectType Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 EggType)
(objectType Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BreadType)
(openable Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(opened Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Microwave_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_17_bar_0_bar_0_bar_30)
(cleanable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isOn Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Microwave_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation CounterTop_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation Cart_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation CounterTop_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation Toaster_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(receptacleAtLocation Microwave_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(receptacleAtLocation HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
(receptacleAtLocation Shelf_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_9_bar_2_bar_1_bar_45)
(receptacleAtLocation CounterTop_bar__plus_96_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_10_bar_2_bar_1_bar_45)
(receptacleAtLocation Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_11_bar_2_bar_1_bar_45)
(receptacleAtLocation Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_12_bar_2_bar_1_bar_45)
(receptacleAtLocation Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_13_bar_2_bar_1_bar_45)
(receptacleAtLocation Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin loc_bar_14_bar_2_bar_1_bar_45)
(receptacleAtLocation HandTowelHolder_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_15_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_16_bar_2_bar_1_bar_45)
(objectAtLocation Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_12_bar_2_bar_1_bar_45)
(objectAtLocation Bread_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
)

        (:goal
            (and
                (exists (?r - receptacle)
                    (exists (?o - object)
                        (and
                            (coolable ?o)
                            (objectType ?o BreadType)
                            (receptacleType ?r FridgeType)
                            (isCool ?o)
                            (inReceptacle ?o ?r)
                        )
                    )
                )
            )
        )
    )
    