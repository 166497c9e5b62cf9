"""Action functions learned by learnact. They call the environment's basic actions,
which must be defined in the namespace that imports or execs this module."""


def commit_files(paths, message):
    """Use commit_files(paths, message) to stage exactly the given paths and commit them with the message. It calls git_add and then git_commit, so the conditions of each of these basic actions must hold when it reaches them. The arguments paths, message are given as the tools take them: names and messages as strings, paths as a list of strings.
    """
    git_add(paths)
    git_commit(message)


def start_branch(branch, base):
    """Use start_branch(branch, base) to make a new branch from a base branch or tag and switch to it. It calls git_create_branch and then git_checkout, so the conditions of each of these basic actions must hold when it reaches them. The arguments branch, base are given as the tools take them: names and messages as strings, paths as a list of strings.
    """
    git_create_branch(branch, base)
    git_checkout(branch)
