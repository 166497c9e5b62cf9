; task: clean some pan and put it in sinkbasin
(define (problem plan_random_316)
(:domain alfred)
(:objects
agent1 - agent
Pan - object
PanType - otype
ArmChairType - rtype
SinkBasinType - rtype
Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Pan_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
ArmChair_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin - receptacle
loc_bar_1_bar_2_bar_1_bar_45 - location
loc_bar_2_bar_2_bar_1_bar_45 - location
loc_bar_3_bar_2_bar_1_bar_45 - location
)
(:init
(= (total-cost) 0)
(canContain SinkBasinType PanType)
(receptacleType ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ArmChairType)
(receptacleType ArmChair_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ArmChairType)
(receptacleType Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin SinkBasinType)
(objectType Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PanType)
(objectType Pan_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PanType)
(isReceptacleObject Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isReceptacleObject Pan_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_2_bar_2_bar_1_bar_45)
(cleanable Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Pan_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Pan_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Pan_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Pan_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin)
(receptacleAtLocation ArmChair_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation ArmChair_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation Pan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(objectAtLocation Pan_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
)

        (:goal
            (and
                (exists (?r - receptacle)
                    (exists (?o - object)
                        (and
                            (cleanable ?o)
                            (objectType ?o PanType)
                            (receptacleType ?r SinkBasinType)
                            (isClean ?o)
                            (inReceptacle ?o ?r)
                        )
                    )
                )
            )
        )
    )
    