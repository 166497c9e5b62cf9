(define (problem plan_two_held)
(:domain alfred)
(:objects
agent1 - agent
Apple - object
Book - object
CellPhone - object
DeskLamp - object
FloorLamp - object
Knife - object
Pen - object
AppleType - otype
BookType - otype
CellPhoneType - otype
DeskLampType - otype
FloorLampType - otype
KnifeType - otype
PenType - otype
BedType - rtype
DeskType - rtype
DrawerType - rtype
GarbageCanType - rtype
SideTableType - rtype
Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
CellPhone_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Pen_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
GarbageCan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_1_bar_2_bar_1_bar_45 - location
loc_bar_2_bar_2_bar_1_bar_45 - location
loc_bar_3_bar_2_bar_1_bar_45 - location
loc_bar_4_bar_2_bar_1_bar_45 - location
loc_bar_5_bar_0_bar_0_bar_30 - location
)
(:init
(= (total-cost) 0)
(canContain BedType BookType)
(canContain BedType CellPhoneType)
(canContain DeskType BookType)
(canContain DeskType CellPhoneType)
(canContain DeskType PenType)
(canContain DrawerType BookType)
(canContain DrawerType CellPhoneType)
(canContain DrawerType KnifeType)
(canContain DrawerType PenType)
(canContain GarbageCanType AppleType)
(canContain GarbageCanType PenType)
(canContain SideTableType AppleType)
(canContain SideTableType BookType)
(canContain SideTableType CellPhoneType)
(canContain SideTableType KnifeType)
(canContain SideTableType PenType)
(receptacleType Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DeskType)
(receptacleType Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BedType)
(receptacleType Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DrawerType)
(receptacleType SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SideTableType)
(receptacleType GarbageCan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 GarbageCanType)
(objectType Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BookType)
(objectType CellPhone_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CellPhoneType)
(objectType DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DeskLampType)
(objectType Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 AppleType)
(objectType Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 KnifeType)
(objectType Pen_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PenType)
(objectType FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 FloorLampType)
(openable Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(opened Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_5_bar_0_bar_0_bar_30)
(pickupable Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(holdsAny agent1)
(holds agent1 Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable CellPhone_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(holdsAny agent1)
(holds agent1 CellPhone_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(toggleable DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(heatable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(coolable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(sliceable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isSliced Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Pen_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(toggleable FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(isToggled FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Pen_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle FloorLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation SideTable_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation GarbageCan_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(objectAtLocation DeskLamp_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(objectAtLocation Apple_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(objectAtLocation Knife_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(objectAtLocation Pen_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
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
                         (objectType ?o BookType)
                         (holds ?a ?o)
                     )
                 )
             )
        )
    )
    