; task: put a clean kettle in sinkbasin
(define (problem plan_random_313)
(:domain alfred)
(:objects
agent1 - agent
Boots - object
Bowl - object
HandTowel - object
Kettle - object
Mug - object
Pillow - object
TeddyBear - object
BootsType - otype
BowlType - otype
HandTowelType - otype
KettleType - otype
MugType - otype
PillowType - otype
TeddyBearType - otype
BedType - rtype
CounterTopType - rtype
DeskType - rtype
DiningTableType - rtype
FridgeType - rtype
SinkBasinType - rtype
StoveBurnerType - rtype
Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Pillow_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
HandTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Bowl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin - receptacle
Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Sink_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin - receptacle
loc_bar_1_bar_2_bar_1_bar_45 - location
loc_bar_2_bar_2_bar_1_bar_45 - location
loc_bar_3_bar_2_bar_1_bar_45 - location
loc_bar_4_bar_2_bar_1_bar_45 - location
loc_bar_5_bar_2_bar_1_bar_45 - location
loc_bar_6_bar_2_bar_1_bar_45 - location
loc_bar_7_bar_2_bar_1_bar_45 - location
loc_bar_8_bar_2_bar_1_bar_45 - location
loc_bar_9_bar_0_bar_0_bar_30 - location
)
(:init
(= (total-cost) 0)
(canContain BedType PillowType)
(canContain CounterTopType BowlType)
(canContain CounterTopType HandTowelType)
(canContain CounterTopType KettleType)
(canContain CounterTopType MugType)
(canContain DeskType BowlType)
(canContain DeskType MugType)
(canContain DiningTableType BowlType)
(canContain DiningTableType HandTowelType)
(canContain DiningTableType KettleType)
(canContain DiningTableType MugType)
(canContain FridgeType BowlType)
(canContain FridgeType MugType)
(canContain SinkBasinType BowlType)
(canContain SinkBasinType HandTowelType)
(canContain SinkBasinType KettleType)
(canContain SinkBasinType MugType)
(canContain StoveBurnerType KettleType)
(receptacleType Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin SinkBasinType)
(receptacleType Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(receptacleType DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DiningTableType)
(receptacleType Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DeskType)
(receptacleType CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(receptacleType Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BedType)
(receptacleType StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 StoveBurnerType)
(receptacleType Sink_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin SinkBasinType)
(objectType Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MugType)
(objectType Pillow_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PillowType)
(objectType HandTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 HandTowelType)
(objectType Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BootsType)
(objectType Bowl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BowlType)
(objectType TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TeddyBearType)
(objectType Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 KettleType)
(isReceptacleObject Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isReceptacleObject Bowl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(opened Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_9_bar_0_bar_0_bar_30)
(cleanable Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isSliced Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Pillow_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable HandTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isOn HandTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Bowl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Bowl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Bowl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Pillow_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin)
(inReceptacle HandTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Bowl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(receptacleAtLocation StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(receptacleAtLocation Sink_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin loc_bar_8_bar_2_bar_1_bar_45)
(objectAtLocation Mug_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation Pillow_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(objectAtLocation HandTowel_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation Boots_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation Bowl_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(objectAtLocation Kettle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
)

        (:goal
            (and
                (exists (?r - receptacle)
                    (exists (?o - object)
                        (and
                            (cleanable ?o)
                            (objectType ?o KettleType)
                            (receptacleType ?r SinkBasinType)
                            (isClean ?o)
                            (inReceptacle ?o ?r)
                        )
                    )
                )
            )
        )
    )
    