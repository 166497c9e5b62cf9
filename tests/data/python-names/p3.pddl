(define (problem p3) (:domain python-names)
  (:objects hall-1 kitchen - room key-b - item)
  (:init (at key-b kitchen) (door hall-1 kitchen) (door kitchen hall-1))
  (:goal (and (held_by key-b) (at key-b hall-1))))
