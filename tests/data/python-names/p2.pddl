(define (problem p2) (:domain python-names)
  (:objects hall-1 kitchen cellar - room key-a key-b - item)
  (:init (at key-a cellar) (at key-b hall-1) (door hall-1 kitchen) (door kitchen cellar) (door cellar kitchen))
  (:goal (and (held_by key-a) (held_by key-b))))
