#!/usr/bin/env python3
"""Predicted wall time of a tuning run on K MPI ranks (docs/distributed.md).

    scripts/mpi_speedup_model.py DIR/checkpoint.json --rollout-ms T --serial-s S \
        --worker-us C [--threads N] [--ranks 1,2,4,8]

The checkpoint of a finished run gives every live batch's size n (its costs) and the job
its stages' scenario counts s, so batch b flies P_b = n_b * s_b rollouts. On K ranks of N
threads each, with rollouts of T ms on average, a batch takes

    T_b(K) = T * ceil(P_b / (K * N)) + C * min(K - 1, ceil(P_b / N) - 1)

(the slowest thread flies ceil(P/(KN)) rollouts; each worker the batch reaches costs C of
messages, and a batch reaches at most one worker per N of its rollouts beyond rank 0's
share), and the run takes S + sum_b T_b(K), S being the work rank 0 does alone.
"""
import argparse
import json
import math
import sys


def batch_pairs(checkpoint):
    job = json.loads(checkpoint["job_text"])
    sizes = []
    for index, batches in enumerate(checkpoint["stage_batches"]):
        if not batches:
            continue
        scenarios = job["stages"][index]["scenarios"]
        if any(not isinstance(s, str) for s in scenarios):
            sys.exit("stage %d lists scenarios with variants: count its flights by hand" % index)
        sizes += [len(b["cost_bits"]) * len(scenarios) for b in batches]
    return sizes


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("checkpoint")
    p.add_argument("--rollout-ms", type=float, required=True)
    p.add_argument("--serial-s", type=float, required=True)
    p.add_argument("--worker-us", type=float, required=True)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--ranks", default="1,2,3,4,8,16,32,64")
    a = p.parse_args()
    with open(a.checkpoint) as f:
        pairs = batch_pairs(json.load(f))
    print("%d live batches, %d rollouts; largest batch %d rollouts" % (len(pairs), sum(pairs), max(pairs)))
    print("| ranks | predicted wall [s] | speed-up | of which communication [s] |")
    print("| ---: | ---: | ---: | ---: |")
    base = None
    for k in (int(x) for x in a.ranks.split(",")):
        threads = k * a.threads
        fly = sum(a.rollout_ms * 1e-3 * math.ceil(n / threads) for n in pairs)
        talk = sum(1e-6 * a.worker_us * min(k - 1, math.ceil(n / a.threads) - 1) for n in pairs)
        total = a.serial_s + fly + talk
        base = base or total
        print("| %d | %.2f | %.2f | %.2f |" % (k, total, base / total, talk))


if __name__ == "__main__":
    main()
