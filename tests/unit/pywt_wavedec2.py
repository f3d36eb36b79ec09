#!/usr/bin/env python3
"""Prints PyWavelets' level-2 db2 wavedec2 (mode symmetric) of a window, for test_wavelet_focus.

usage: pywt_wavedec2.py INPUT   (first line "rows cols", then one value per line)
Output: each sub-band as "rows cols" then its values row-major, in wavedec2's order cA2, cH2,
cV2, cD2, cH1, cV1, cD1; then equation 9, |h|^2 / (|f|^2 - |h|^2). Exits 1 without pywt.
"""
import sys

try:
    import numpy as np
    import pywt
except ImportError:
    sys.exit(1)


def main():
    with open(sys.argv[1]) as f:
        rows, cols = (int(t) for t in f.readline().split())
        data = np.array([float(line) for line in f]).reshape(rows, cols)
    coeffs = pywt.wavedec2(data, "db2", mode="symmetric", level=2)
    bands = [coeffs[0]] + list(coeffs[1]) + list(coeffs[2])
    for band in bands:
        print(band.shape[0], band.shape[1])
        for value in band.ravel():
            print(repr(float(value)))
    detail = sum(float((b ** 2).sum()) for b in bands[1:])
    print(repr(detail / (float((data ** 2).sum()) - detail)))


if __name__ == "__main__":
    main()
