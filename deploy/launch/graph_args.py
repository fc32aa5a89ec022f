"""Editing a graph service's argument list: the launcher's --set and the systemd units' generator
(deploy/systemd/make_units.py) apply overrides with the same rule. Standard library only."""


def set_arg(args, flag, value):
    """Replace flag's value in args ('--flag v' or '--flag=v'), or append '--flag value'."""
    for i, arg in enumerate(args):
        if arg == flag:
            if i + 1 < len(args) and not args[i + 1].startswith("--"):
                args[i + 1] = value
            else:
                args.insert(i + 1, value)
            return
        if arg.startswith(flag + "="):
            args[i] = f"{flag}={value}"
            return
    args += [flag, value]
