"""What every console script does with bad input and with Ctrl-C.

Bad input (a missing or unreadable file, a malformed scenario or parameter file, an
unknown name, a bad number) is answered with one line on stderr, ``PROG: error: what is
wrong and where``, and exit status 2, argparse's convention; Ctrl-C with
``PROG: interrupted`` and 130. Set ``SPSOIPF_TRACEBACK=1`` to see the traceback instead.
"""
import argparse
import functools
import math
import os
import sys

import yaml

USAGE = 2
"""Exit status for bad input (argparse's)."""
INTERRUPTED = 130
"""Exit status after Ctrl-C (128 + SIGINT, as a shell reports it)."""
BAD_INPUT = (OSError, ValueError, yaml.YAMLError)
"""What bad input raises: files that are not there or not readable, values out of their
range or of the wrong form (core.sim.scenario, core.method.config and the parameter files raise
ValueError naming the field)."""


def console(prog):
    """Decorate a console script's ``main(argv=None) -> exit status`` as the module
    says."""
    def wrap(main):
        @functools.wraps(main)
        def run(*args, **kwargs):
            try:
                return main(*args, **kwargs)
            except KeyboardInterrupt:
                print(f'{prog}: interrupted', file=sys.stderr)
                return INTERRUPTED
            except BAD_INPUT as exc:
                if os.environ.get('SPSOIPF_TRACEBACK'):
                    raise
                print(f'{prog}: error: {one_line(exc)}', file=sys.stderr)
                return USAGE
        return run
    return wrap


def one_line(exc):
    """The message of ``exc`` on one line (a YAML error's marks folded in)."""
    text = str(exc) or type(exc).__name__
    return ' '.join(part.strip() for part in text.splitlines() if part.strip())


def number(kind=float, low=-math.inf, high=math.inf):
    """An argparse type: a finite ``kind`` (int or float) in [low, high]."""
    def parse(text):
        try:
            value = kind(text)
        except ValueError:
            what = 'an integer' if kind is int else 'a number'
            raise argparse.ArgumentTypeError(f'{text!r} is not {what}') from None
        if not math.isfinite(value) or not low <= value <= high:
            raise argparse.ArgumentTypeError(f'{text} is outside [{low:g}, {high:g}]')
        return value
    return parse


def overrides(pairs):
    """``-p NAME:=VALUE`` strings -> {name: value} (the value read as YAML, as ros2's
    ``-p`` reads it); ValueError naming the one that is not of that form."""
    values = {}
    for pair in pairs:
        name, sep, text = pair.partition(':=')
        if not sep or not name:
            raise ValueError(f'-p {pair}: expected NAME:=VALUE')
        values[name] = yaml.safe_load(text)
    return values
