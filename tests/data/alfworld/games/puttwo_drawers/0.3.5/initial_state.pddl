(define (problem plan_puttwo_drawers)
(:domain alfred)
(:objects
agent1 - agent
AlarmClock - object
Book - object
CD - object
CellPhone - object
Cloth - object
Laptop - object
Pen - object
Pencil - object
AlarmClockType - otype
BookType - otype
CDType - otype
CellPhoneType - otype
ClothType - otype
LaptopType - otype
PenType - otype
PencilType - otype
BedType - rtype
DeskType - rtype
DrawerType - rtype
DresserType - rtype
LaundryHamperType - rtype
ShelfType - rtype
CellPhone_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
CellPhone_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
CellPhone_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Pencil_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Pen_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
AlarmClock_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Cloth_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Laptop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - object
Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Drawer_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Shelf_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
Shelf_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
LaundryHamper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 - receptacle
loc_bar_1_bar_2_bar_1_bar_45 - location
loc_bar_2_bar_2_bar_1_bar_45 - location
loc_bar_3_bar_2_bar_1_bar_45 - location
loc_bar_4_bar_2_bar_1_bar_45 - location
loc_bar_5_bar_2_bar_1_bar_45 - location
loc_bar_6_bar_2_bar_1_bar_45 - location
loc_bar_7_bar_2_bar_1_bar_45 - location
loc_bar_8_bar_0_bar_0_bar_30 - location
)
(:init
(= (total-cost) 0)
(canContain BedType BookType)
(canContain BedType CellPhoneType)
(canContain BedType LaptopType)
(canContain DeskType AlarmClockType)
(canContain DeskType BookType)
(canContain DeskType CDType)
(canContain DeskType CellPhoneType)
(canContain DeskType ClothType)
(canContain DeskType LaptopType)
(canContain DeskType PenType)
(canContain DeskType PencilType)
(canContain DrawerType BookType)
(canContain DrawerType CDType)
(canContain DrawerType CellPhoneType)
(canContain DrawerType ClothType)
(canContain DrawerType PenType)
(canContain DrawerType PencilType)
(canContain DresserType AlarmClockType)
(canContain DresserType BookType)
(canContain DresserType CDType)
(canContain DresserType CellPhoneType)
(canContain DresserType ClothType)
(canContain DresserType LaptopType)
(canContain DresserType PenType)
(canContain DresserType PencilType)
(canContain LaundryHamperType ClothType)
(canContain ShelfType AlarmClockType)
(canContain ShelfType BookType)
(canContain ShelfType CDType)
(canContain ShelfType CellPhoneType)
(canContain ShelfType ClothType)
(canContain ShelfType PenType)
(canContain ShelfType PencilType)
(receptacleType Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DresserType)
(receptacleType Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DrawerType)
(receptacleType Drawer_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DrawerType)
(receptacleType Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 DeskType)
(receptacleType Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BedType)
(receptacleType Shelf_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ShelfType)
(receptacleType Shelf_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ShelfType)
(receptacleType LaundryHamper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 LaundryHamperType)
(objectType CellPhone_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CellPhoneType)
(objectType CellPhone_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CellPhoneType)
(objectType CellPhone_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CellPhoneType)
(objectType Pencil_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PencilType)
(objectType Pen_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 PenType)
(objectType AlarmClock_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 AlarmClockType)
(objectType Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 BookType)
(objectType Cloth_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 ClothType)
(objectType Laptop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 LaptopType)
(objectType CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 CDType)
(openable Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(openable Drawer_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(atLocation agent1 loc_bar_8_bar_0_bar_0_bar_30)
(pickupable CellPhone_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable CellPhone_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable CellPhone_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Pencil_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Pen_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable AlarmClock_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(cleanable Cloth_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Cloth_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable Laptop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(pickupable CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle CellPhone_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle CellPhone_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle CellPhone_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Pencil_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Pen_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Shelf_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle AlarmClock_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Shelf_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Cloth_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 LaundryHamper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle Laptop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(inReceptacle CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00)
(receptacleAtLocation Dresser_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(receptacleAtLocation Drawer_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation Drawer_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_2_bar_2_bar_1_bar_45)
(receptacleAtLocation Desk_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(receptacleAtLocation Bed_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(receptacleAtLocation Shelf_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(receptacleAtLocation Shelf_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(receptacleAtLocation LaundryHamper_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(objectAtLocation CellPhone_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_1_bar_2_bar_1_bar_45)
(objectAtLocation CellPhone_bar__plus_98_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation CellPhone_bar__plus_97_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(objectAtLocation Pencil_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
(objectAtLocation Pen_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_5_bar_2_bar_1_bar_45)
(objectAtLocation AlarmClock_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_6_bar_2_bar_1_bar_45)
(objectAtLocation Book_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(objectAtLocation Cloth_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_7_bar_2_bar_1_bar_45)
(objectAtLocation Laptop_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_4_bar_2_bar_1_bar_45)
(objectAtLocation CD_bar__plus_99_dot_00_bar__plus_00_dot_00_bar__plus_00_dot_00 loc_bar_3_bar_2_bar_1_bar_45)
)

                (:goal
                    (and
                        (exists (?r - receptacle)
                            (exists (?o1 - object)
                                (and
                                    (objectType ?o1 CellPhoneType)
                                    (receptacleType ?r DrawerType)
                                    (inReceptacle ?o1 ?r)
                                    (exists (?o2 - object)
                                        (and
                                            (not (= ?o1 ?o2))
                                            (objectType ?o2 CellPhoneType)
                                            (receptacleType ?r DrawerType)
                                            (inReceptacle ?o2 ?r)
                                        )
                                    )
                                )
                            )
                        )
                    )
                )
            )
            