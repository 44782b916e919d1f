"""ccx_csv.py: what the compare_*.py scripts share: the CSV files they read (ccx_history's and
reference_fe's series.csv: '#' comment lines, one header row, numbers) and their options."""
import csv
import sys


def rows(path):
    """(header, rows of floats) of a CSV file; '#' lines and empty rows skipped"""
    with open(path) as f:
        r = [x for x in csv.reader(line for line in f if not line.startswith("#"))]
    return r[0], [[float(v) for v in x] for x in r[1:] if x]


def options(argv, name, tol, plot=False):
    """(tol, plot path or None) from the options after the 3 positional arguments, or None
    (message on stderr) for an unknown or incomplete one"""
    out, rest = None, argv[4:]
    while rest:
        if rest[0] == "--tol" and len(rest) > 1:
            tol = float(rest[1])
        elif plot and rest[0] == "--plot" and len(rest) > 1:
            out = rest[1]
        else:
            print("%s: unknown or incomplete option %s" % (name, rest[0]), file=sys.stderr)
            return None
        rest = rest[2:]
    return tol, out
