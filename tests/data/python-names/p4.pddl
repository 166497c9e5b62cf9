(define (problem p4) (:domain python-names)
  (:objects hall-1 kitchen - room key-a key-b - item)
  (:init (at key-a kitchen) (at key-b kitchen) (door hall-1 kitchen) (door kitchen hall-1))
  (:goal (and (held_by key-a) (held-by key-b hall-1))))
