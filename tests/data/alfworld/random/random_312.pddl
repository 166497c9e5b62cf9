; task: examine the plunger with the desklamp
(define (problem plan_random_312)
(:domain alfred)
(:objects
agent1 - agent
Apple - object
BasketBall - object
DeskLamp - object
Egg - object
FloorLamp - object
Pen - object
Plunger - object
TeddyBear - object
AppleType - otype
BasketBallType - otype
DeskLampType - otype
EggType - otype
FloorLampType - otype
PenType - otype
PlungerType - otype
TeddyBearType - otype
CounterTopType - rtype
DiningTableType - rtype
DrawerType - rtype
ShelfType - rtype
SinkBasinType - rtype
ToiletPaperHangerType - rtype
BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
BasketBall_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Pen_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Plunger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin - receptacle
Shelf_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Shelf_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_1_bar_2_bar_1_bar_45 - location
loc_bar_2_bar_2_bar_1_bar_45 - location
loc_bar_3_bar_2_bar_1_bar_45 - location
loc_bar_4_bar_2_bar_1_bar_45 - location
loc_bar_5_bar_2_bar_1_bar_45 - location
loc_bar_6_bar_2_bar_1_bar_45 - location
loc_bar_7_bar_0_bar_0_bar_30 - location
)
(:init
(= (total-cost) 0)
(canContain CounterTopType AppleType)
(canContain CounterTopType BasketBallType)
(canContain CounterTopType EggType)
(canContain CounterTopType PenType)
(canContain DiningTableType AppleType)
(canContain DiningTableType BasketBallType)
(canContain DiningTableType EggType)
(canContain DiningTableType PenType)
(canContain DrawerType PenType)
(canContain ShelfType PenType)
(canContain SinkBasinType AppleType)
(canContain SinkBasinType EggType)
(receptacleType Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin SinkBasinType)
(receptacleType Shelf_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ShelfType)
(receptacleType ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletPaperHangerType)
(receptacleType DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DiningTableType)
(receptacleType Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DrawerType)
(receptacleType Shelf_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ShelfType)
(receptacleType CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CounterTopType)
(objectType BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BasketBallType)
(objectType BasketBall_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BasketBallType)
(objectType Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 EggType)
(objectType TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 TeddyBearType)
(objectType DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DeskLampType)
(objectType Pen_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PenType)
(objectType Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 AppleType)
(objectType Plunger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PlungerType)
(objectType FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FloorLampType)
(openable Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_7_bar_0_bar_0_bar_30)
(pickupable BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable BasketBall_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isClean TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(toggleable DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isHot DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Pen_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Plunger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(toggleable FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin)
(inReceptacle BasketBall_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Shelf_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Shelf_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Pen_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin)
(inReceptacle Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Shelf_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Plunger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Shelf_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation Sink_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00_bar_SinkBasin loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation Shelf_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation ToiletPaperHanger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation DiningTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation Shelf_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation CounterTop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(objectAtLocation BasketBall_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(objectAtLocation BasketBall_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation Egg_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(objectAtLocation TeddyBear_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation Pen_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(objectAtLocation Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(objectAtLocation Plunger_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(objectAtLocation FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
)

        (:goal
             (and
                 (exists (?ot - object
                          ?r - receptacle
                          ?a - agent
                          ?l - location)
                     (and
                         (objectType ?ot DeskLampType)
                         (toggleable ?ot)
                         (isToggled ?ot)
                         (receptacleAtLocation ?r ?l)
                         (atLocation ?a ?l)
                         (inReceptacle ?ot ?r)
                     )
                 )
                 (exists (?o - object
                          ?a - agent)
                     (and
                         (objectType ?o PlungerType)
                         (holds ?a ?o)
                     )
                 )
             )
        )
    )
    