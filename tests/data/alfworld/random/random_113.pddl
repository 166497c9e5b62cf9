; task: put a cd in bathtubbasin
(define (problem plan_random_113)
(:domain alfred)
(:objects
agent1 - agent
CD - object
CDType - otype
BathtubBasinType - rtype
MicrowaveType - rtype
CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Bathtub_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_BathtubBasin - receptacle
loc_bar_1_bar_2_bar_1_bar_45 - location
loc_bar_2_bar_2_bar_1_bar_45 - location
loc_bar_3_bar_0_bar_0_bar_30 - location
)
(:init
(= (total-cost) 0)
(receptacleType Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 MicrowaveType)
(receptacleType Bathtub_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_BathtubBasin BathtubBasinType)
(objectType CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CDType)
(openable Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_3_bar_0_bar_0_bar_30)
(pickupable CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Bathtub_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_BathtubBasin)
(receptacleAtLocation Microwave_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation Bathtub_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_BathtubBasin loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
)

        (:goal
            (and
                (exists (?r - receptacle)
                    (exists (?o - object)
                        (and
                            (inReceptacle ?o ?r)
                            (objectType ?o CDType)
                            (receptacleType ?r BathtubBasinType)
                        )
                    )
                )
            )
        )
    )
    