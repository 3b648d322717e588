"""The argument parser of every Python tool: argparse, with the toolkit's error line.

A malformed command line exits 1 (bad input, docs/design.md "Errors") with the usage and
`error: (command line): <what>`; an option the command does not take is named with the options
it does take, as `error: (command line): --x: one of --a, --b`.
"""
import argparse
import sys


class Parser(argparse.ArgumentParser):
    def __init__(self, doc=None, **kwargs):
        """doc: the tool's docstring; its first paragraph is the description, the rest the epilog."""
        if doc is not None:
            head, _, rest = doc.strip().partition("\n\n")
            kwargs.setdefault("description", head)
            kwargs.setdefault("epilog", rest or None)
            kwargs.setdefault("formatter_class", argparse.RawDescriptionHelpFormatter)
        super().__init__(**kwargs)

    def error(self, message):
        self.print_usage(sys.stderr)
        print("error: (command line): %s" % message, file=sys.stderr)
        sys.exit(1)

    def fail(self, key, expected):
        """A value the parser took but the tool does not: the toolkit's error line, exit 1."""
        print("error: (command line): %s: %s" % (key, expected), file=sys.stderr)
        sys.exit(1)

    def options(self):
        return [s for a in self._actions for s in a.option_strings if s.startswith("--") and s != "--help"]

    def parse(self, argv=None):
        """parse_args, naming an unknown option with the options of the (sub)command it went to."""
        args, unknown = self.parse_known_args(argv)
        if unknown:
            parser = self
            for a in self._actions:  # the subcommand's parser, if there is one
                if isinstance(a, argparse._SubParsersAction) and getattr(args, a.dest, None) in a.choices:
                    parser = a.choices[getattr(args, a.dest)]
            bad = unknown[0]
            if bad.startswith("-"):
                self.fail(bad.split("=")[0], "one of " + ", ".join(parser.options()))
            self.fail(bad, "no further argument (%s)" % parser.format_usage().strip())
        return args
