; Written for learnact's tests in the style of the IPC 2006 storage problems (the collection's
; own p01 is not in the copy this was taken from).
(define (problem storage-1)
(:domain Storage-Propositional)
(:objects
	depot0-1-1 container-0-0 - storearea
	hoist0 - hoist
	crate0 - crate
	container0 - container
	depot0 - depot
	loadarea - transitarea)
(:init
	(connected depot0-1-1 loadarea)
	(connected loadarea depot0-1-1)
	(in depot0-1-1 depot0)
	(on crate0 container-0-0)
	(in crate0 container0)
	(in container-0-0 container0)
	(connected container-0-0 loadarea)
	(connected loadarea container-0-0)
	(clear depot0-1-1)
	(at hoist0 loadarea)
	(available hoist0))
(:goal (and (in crate0 depot0)))
)
