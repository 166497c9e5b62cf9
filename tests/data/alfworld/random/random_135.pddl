; task: put a ladle in laundryhamper
(define (problem plan_random_135)
(:domain alfred)
(:objects
agent1 - agent
Knife - object
Ladle - object
PaperTowelRoll - object
KnifeType - otype
LadleType - otype
PaperTowelRollType - otype
ArmChairType - rtype
CabinetType - rtype
CartType - rtype
CounterTopType - rtype
FridgeType - rtype
HandTowelHolderType - rtype
LaundryHamperType - rtype
MicrowaveType - rtype
OttomanType - rtype
PaintingHangerType - rtype
SinkBasinType - rtype
StoveBurnerType - rtype
Ladle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
PaperTowelRoll_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
PaintingHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin - receptacle
Ottoman_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
PaintingHanger_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Cart_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
LaundryHamper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_10_bar_2_bar_1_bar_45 - location
loc_bar_11_bar_2_bar_1_bar_45 - location
loc_bar_12_bar_2_bar_1_bar_45 - location
loc_bar_13_bar_2_bar_1_bar_45 - location
loc_bar_14_bar_0_bar_0_bar_30 - location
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
(canContain CabinetType LadleType)
(canContain CounterTopType KnifeType)
(canContain CounterTopType LadleType)
(canContain SinkBasinType KnifeType)
(canContain SinkBasinType LadleType)
(receptacleType Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FridgeType)
(receptacleType PaintingHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PaintingHangerType)
(receptacleType Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CabinetType)
(receptacleType Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin SinkBasinType)
(receptacleType Ottoman_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 OttomanType)
(receptacleType ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ArmChairType)
(receptacleType PaintingHanger_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PaintingHangerType)
(receptacleType Cart_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CartType)
(receptacleType HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 HandTowelHolderType)
(receptacleType StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 StoveBurnerType)
(receptacleType Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MicrowaveType)
(receptacleType LaundryHamper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 LaundryHamperType)
(receptacleType CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(objectType Ladle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 LadleType)
(objectType PaperTowelRoll_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PaperTowelRollType)
(objectType Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 KnifeType)
(openable Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_14_bar_0_bar_0_bar_30)
(cleanable Ladle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Ladle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable PaperTowelRoll_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Ladle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 LaundryHamper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle PaperTowelRoll_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation Fridge_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation PaintingHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation Cabinet_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation Ottoman_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(receptacleAtLocation PaintingHanger_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(receptacleAtLocation Cart_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_8_bar_2_bar_1_bar_45)
(receptacleAtLocation HandTowelHolder_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_9_bar_2_bar_1_bar_45)
(receptacleAtLocation StoveBurner_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_10_bar_2_bar_1_bar_45)
(receptacleAtLocation Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_11_bar_2_bar_1_bar_45)
(receptacleAtLocation LaundryHamper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_12_bar_2_bar_1_bar_45)
(receptacleAtLocation CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_13_bar_2_bar_1_bar_45)
(objectAtLocation Ladle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_12_bar_2_bar_1_bar_45)
(objectAtLocation PaperTowelRoll_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(objectAtLocation Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_10_bar_2_bar_1_bar_45)
)

        (:goal
            (and
                (exists (?r - receptacle)
                    (exists (?o - object)
                        (and
                            (inReceptacle ?o ?r)
                            (objectType ?o LadleType)
                            (receptacleType ?r LaundryHamperType)
                        )
                    )
                )
            )
        )
    )
    