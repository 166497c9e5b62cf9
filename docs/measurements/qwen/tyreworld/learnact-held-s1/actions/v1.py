"""Action functions learned by learnact. They call the environment's basic actions,
which must be defined in the namespace that imports or execs this module."""
