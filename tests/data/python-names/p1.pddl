(define (problem p1) (:domain python-names)
  (:objects hall-1 kitchen - room key-a - item)
  (:init (at key-a hall-1) (door hall-1 kitchen) (door kitchen hall-1))
  (:goal (and (held_by key-a))))
