; task: put a statue in countertop
(define (problem plan_random_127)
(:domain alfred)
(:objects
agent1 - agent
SoapBottle - object
Statue - object
SoapBottleType - otype
StatueType - otype
BathtubBasinType - rtype
CounterTopType - rtype
SinkBasinType - rtype
SoapBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Statue_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Bathtub_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_BathtubBasin - receptacle
Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin - receptacle
loc_bar_1_bar_2_bar_1_bar_45 - location
loc_bar_2_bar_2_bar_1_bar_45 - location
loc_bar_3_bar_2_bar_1_bar_45 - location
)
(:init
(= (total-cost) 0)
(canContain CounterTopType SoapBottleType)
(canContain CounterTopType StatueType)
(receptacleType CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(receptacleType Bathtub_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_BathtubBasin BathtubBasinType)
(receptacleType Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin SinkBasinType)
(objectType SoapBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SoapBottleType)
(objectType Statue_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 StatueType)
(atLocation agent1 loc_bar_3_bar_2_bar_1_bar_45)
(pickupable SoapBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(holdsAny agent1)
(holds agent1 SoapBottle_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Statue_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Statue_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation Bathtub_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_BathtubBasin loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation Statue_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
)

        (:goal
            (and
                (exists (?r - receptacle)
                    (exists (?o - object)
                        (and
                            (inReceptacle ?o ?r)
                            (objectType ?o StatueType)
                            (receptacleType ?r CounterTopType)
                        )
                    )
                )
            )
        )
    )
    