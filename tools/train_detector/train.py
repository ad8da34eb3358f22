"""Trains the detector on `scorpion synth` sets and exports it to ONNX (see __main__.py)."""

import copy
import math
import os
import time

import torch

from .dataset import SynthSet
from .loss import detection_loss
from .model import Detector, Exported


class Ema:
    """An exponential moving average of the weights, ramped up as YOLOv5 does: early weights
    change fast and would drag the average."""

    def __init__(self, model, decay=0.999, ramp=200):
        self.model = copy.deepcopy(model).eval()
        self.decay, self.ramp, self.updates = decay, ramp, 0
        for p in self.model.parameters():
            p.requires_grad_(False)

    @torch.no_grad()
    def update(self, model):
        self.updates += 1
        d = self.decay * (1 - math.exp(-self.updates / self.ramp))
        live = model.state_dict()
        for k, v in self.model.state_dict().items():
            if v.dtype.is_floating_point:
                v.mul_(d).add_(live[k].detach(), alpha=1 - d)
            else:
                v.copy_(live[k])


def export_onnx(model, width, height, path):
    """The Ultralytics layout [1, 4+nc, N], static shape, opset 12: what cv::dnn 4.6 loads."""
    graph = Exported(copy.deepcopy(model).eval(), width, height).eval()
    dummy = torch.zeros(1, 3, height, width)
    torch.onnx.export(graph, dummy, path, opset_version=12, input_names=["images"],
                      output_names=["output0"], do_constant_folding=True)


def lr_at(step, total, base, warmup):
    if step < warmup:
        return base * (step + 1) / warmup
    t = (step - warmup) / max(1, total - warmup)
    return base * (0.02 + 0.98 * 0.5 * (1 + math.cos(math.pi * t)))


def train(args, log=print):
    torch.manual_seed(args.seed)
    torch.set_num_threads(args.threads)
    g = torch.Generator().manual_seed(args.seed)
    data = SynthSet(args.data, args.width, args.height, limit=args.limit, log=log)
    log(f"train_detector: {len(data)} images, classes {data.classes}, input {args.width}x{args.height}")
    model = Detector(len(data.classes), args.channels)
    ema = Ema(model)
    decay, no_decay = [], []
    for n, p in model.named_parameters():
        (no_decay if p.ndim <= 1 else decay).append(p)
    opt = torch.optim.AdamW([{"params": decay, "weight_decay": 5e-4}, {"params": no_decay, "weight_decay": 0}],
                            lr=args.lr, betas=(0.9, 0.999))
    per_epoch = len(data) // args.batch
    total = args.iterations or args.epochs * per_epoch
    if args.minutes:
        # A wall-clock budget on a shared machine: the schedule follows the fraction of the
        # budget spent, so the learning rate has decayed when time is up (not reproducible
        # step for step: the log says how many steps it made).
        total = 10**9
    start = time.time()
    step = 0
    os.makedirs(args.out, exist_ok=True)
    if args.minutes:
        log(f"train_detector: {args.minutes} minutes of batches of {args.batch}")
    else:
        log(f"train_detector: {total} iterations of {args.batch} ({total / per_epoch:.1f} epochs)")
    while step < total:
        order = torch.randperm(len(data), generator=g)
        for k in range(per_epoch):
            if step >= total:
                break
            idx = order[k * args.batch : (k + 1) * args.batch]
            x, labels = data.batch(idx, g, augment=True)
            if args.minutes:
                spent = (time.time() - start) / (60 * args.minutes)
                if spent >= 1:
                    total = step
                    break
                lr = lr_at(int(spent * 100000), 100000, args.lr, 0) * min(1, (step + 1) / args.warmup)
            else:
                lr = lr_at(step, total, args.lr, args.warmup)
            for group in opt.param_groups:
                group["lr"] = lr
            model.train()
            loss, box, cls = detection_loss(model(x), labels, len(data.classes))
            opt.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), 10.0)
            opt.step()
            ema.update(model)
            step += 1
            if step % 25 == 0 or step == total:
                el = time.time() - start
                log(f"  step {step}/{total if not args.minutes else '-'} loss {loss.item():.3f} (box {box.item():.3f} cls {cls.item():.3f})"
                    f" lr {opt.param_groups[0]['lr']:.5f} {el / step:.2f} s/step, {el / 60:.1f} min")
            if args.checkpoint_every and step % args.checkpoint_every == 0:
                log(f"  checkpoint at step {step}")
                save(ema.model, data.classes, args, os.path.join(args.out, f"step{step}"))
    save(ema.model, data.classes, args, args.out)
    log(f"train_detector: {step} steps ({step / per_epoch:.2f} epochs)")
    log(f"train_detector: done in {(time.time() - start) / 60:.1f} min, model in {args.out}")
    return ema.model, data.classes


def save(model, classes, args, folder):
    os.makedirs(folder, exist_ok=True)
    torch.save({"state": model.state_dict(), "classes": classes, "channels": args.channels,
                "width": args.width, "height": args.height}, os.path.join(folder, "detector.pt"))
    export_onnx(model, args.width, args.height, os.path.join(folder, args.name + ".onnx"))
    with open(os.path.join(folder, args.name + ".names"), "w") as f:
        f.write("".join(c + "\n" for c in classes))
