"""The one exception family the command line turns into a one-line message and an exit code.

Anything raised as an ``InputError`` is the user's input being unusable (a file, scenario or field
named in the message), not a bug: ``p4p-sumo`` prints ``p4p-sumo: error: <message>`` and exits
with ``exit_code``. Everything else is a bug and keeps its traceback.
"""


class InputError(Exception):
    """Bad input, reported in one line that names the file, scenario or field."""

    exit_code = 2
