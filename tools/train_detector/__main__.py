"""python3 -m train_detector --data DIR [--data DIR...] --out DIR [options]: trains and exports."""

import argparse
import sys


def main():
    try:
        import torch  # noqa: F401
    except ImportError:
        sys.exit("train_detector: PyTorch is missing; install Debian's python3-torch "
                 "(apt-get install python3-torch)")
    from .train import train

    p = argparse.ArgumentParser(prog="train_detector", description=__doc__)
    p.add_argument("--data", action="append", required=True, help="a `scorpion synth` folder (repeat)")
    p.add_argument("--out", required=True, help="where the model, its names and checkpoints go")
    p.add_argument("--name", default="scorpion-objects", help="file stem of the .onnx and .names")
    p.add_argument("--input", default="416x256", help="network input WIDTHxHEIGHT (multiples of 16)")
    p.add_argument("--channels", type=int, default=32, help="width of the stride-4 stage (8 and 16 get 2x and 4x)")
    p.add_argument("--epochs", type=int, default=30)
    p.add_argument("--iterations", type=int, default=0, help="overrides --epochs when given")
    p.add_argument("--minutes", type=float, default=0,
                   help="a wall-clock budget instead (the schedule follows the time spent)")
    p.add_argument("--batch", type=int, default=16)
    p.add_argument("--lr", type=float, default=3e-3)
    p.add_argument("--warmup", type=int, default=50)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--limit", type=int, default=None, help="read at most this many images")
    p.add_argument("--checkpoint-every", type=int, default=0, help="export every N steps too")
    args = p.parse_args()
    try:
        args.width, args.height = (int(v) for v in args.input.lower().split("x"))
    except ValueError:
        sys.exit(f"train_detector: --input '{args.input}': give WIDTHxHEIGHT, e.g. 416x256")
    if args.width % 16 or args.height % 16:
        sys.exit(f"train_detector: --input {args.input}: both sides must be multiples of 16")
    train(args, log=lambda m: print(m, flush=True))


if __name__ == "__main__":
    main()
