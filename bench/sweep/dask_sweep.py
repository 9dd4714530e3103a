"""The Python half of bench/sweep/run: the sweep on 2 threads of this process and on a Dask
LocalCluster of 2 worker processes; both must equal the CLI's CSV number for number.
(A file, not a here-document: Dask's worker processes import the main module again.)"""
import sys
import time

import numpy as np
import pandas as pd

import csmp


def same(a, b):
    return a.shape == b.shape and np.array_equal(a.to_numpy(float), b.to_numpy(float),
                                                 equal_nan=True)


def main():
    from dask.distributed import Client, LocalCluster

    deck, csv, qc_n, ps_n = sys.argv[1:5]
    m = csmp.load(deck)
    grid = {"QC": f"200:400:{qc_n}", "PS": f"800:1000:{ps_n}"}
    t = time.perf_counter()
    local = csmp.sweep(m, grid=grid, jobs=2)
    t_local = time.perf_counter() - t
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=":0") as cluster, Client(cluster) as client:
        csmp.sweep(m, grid={"QC": "200:200:1"}, client=client)  # workers up, model translated
        t = time.perf_counter()
        dask = csmp.sweep(m, grid=grid, client=client)
        t_dask = time.perf_counter() - t
    cli = pd.read_csv(csv, float_precision="round_trip")
    assert same(local, dask), "Dask's table differs from the threaded one"
    assert same(local, cli), "Python's table differs from the CLI's CSV"
    print(f"  Python, 2 threads: {t_local:6.2f} s; Dask LocalCluster, 2 workers: {t_dask:6.2f} s;"
          " the same numbers as the CLI's CSV")


if __name__ == "__main__":
    main()
