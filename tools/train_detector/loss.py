"""Target assignment and the loss: centre cells per object, GIoU on boxes, quality focal loss on
class scores (the target of a positive cell rises with the IoU its box reaches, from a floor: a
small object's box starts far off, and a target of its IoU alone taught the class scores of
bottles to stay under any threshold)."""

import torch
import torch.nn.functional as F

from .model import STRIDES, decode, grid

# Which stride sees an object, by its longer side in input px (they overlap).
LEVEL_RANGES = {8: (0.0, 96.0), 16: (48.0, 1e9)}
# A positive cell's class target: QUALITY_FLOOR + (1 - QUALITY_FLOOR) * IoU.
QUALITY_FLOOR = 0.25


def box_xyxy(b):
    cx, cy, w, h = b.unbind(-1)
    return torch.stack([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2], -1)


def giou(a, b):
    """IoU and GIoU of paired xyxy boxes."""
    ix1, iy1 = torch.max(a[:, 0], b[:, 0]), torch.max(a[:, 1], b[:, 1])
    ix2, iy2 = torch.min(a[:, 2], b[:, 2]), torch.min(a[:, 3], b[:, 3])
    inter = (ix2 - ix1).clamp(min=0) * (iy2 - iy1).clamp(min=0)
    area_a = (a[:, 2] - a[:, 0]).clamp(min=0) * (a[:, 3] - a[:, 1]).clamp(min=0)
    area_b = (b[:, 2] - b[:, 0]).clamp(min=0) * (b[:, 3] - b[:, 1]).clamp(min=0)
    union = area_a + area_b - inter + 1e-7
    iou = inter / union
    cw = torch.max(a[:, 2], b[:, 2]) - torch.min(a[:, 0], b[:, 0])
    ch = torch.max(a[:, 3], b[:, 3]) - torch.min(a[:, 1], b[:, 1])
    hull = cw * ch + 1e-7
    return iou, iou - (hull - union) / hull


def assign(labels, h, w, stride):
    """Per image, for each of the h*w cells: the index of its object or -1. A cell is positive for
    an object of this level when its centre is within one stride of the object's centre; a cell
    claimed by two objects goes to the smaller."""
    gx, gy = grid(h, w, stride)
    lo, hi = LEVEL_RANGES[stride]
    out = []
    for lab in labels:
        owner = torch.full((h * w,), -1, dtype=torch.long)
        if len(lab):
            x1, y1, x2, y2 = lab[:, 1], lab[:, 2], lab[:, 3], lab[:, 4]
            side = torch.max(x2 - x1, y2 - y1)
            cx, cy = (x1 + x2) / 2, (y1 + y2) / 2
            ok = (side >= lo) & (side <= hi)
            near = ((gx[None] - cx[:, None]).abs() <= stride) & ((gy[None] - cy[:, None]).abs() <= stride)
            near &= ok[:, None]
            area = ((x2 - x1) * (y2 - y1))[:, None].expand_as(near)
            cost = torch.where(near, area, torch.full_like(area, float("inf")))
            best, idx = cost.min(0)
            owner = torch.where(torch.isfinite(best), idx, owner)
        out.append(owner)
    return torch.stack(out)


def detection_loss(raw_levels, labels, classes, box_weight=5.0):
    """Mean loss over the positive cells of the batch; also (box, cls) parts for the log."""
    cls_terms, box_terms, positives = [], [], 0
    flat = torch.cat(labels)
    offsets = torch.tensor([0] + [len(lab) for lab in labels[:-1]]).cumsum(0)
    for raw, stride in zip(raw_levels, STRIDES):
        b, _, h, w = raw.shape
        boxes, logits = decode(raw, stride)
        owner = assign(labels, h, w, stride)
        target = torch.zeros_like(logits)
        pos = owner >= 0
        if pos.any():
            bi, ci = torch.nonzero(pos, as_tuple=True)
            gt = flat[owner[bi, ci] + offsets[bi]]
            pred = box_xyxy(boxes[bi, ci])
            iou, g = giou(pred, gt[:, 1:])
            box_terms.append((1 - g).sum())
            target[bi, ci, gt[:, 0].long()] = QUALITY_FLOOR + (1 - QUALITY_FLOOR) * iou.detach().clamp(min=0)
            positives += len(bi)
        p = torch.sigmoid(logits)
        qfl = F.binary_cross_entropy_with_logits(logits, target, reduction="none") * (p - target).abs().pow(2)
        cls_terms.append(qfl.sum())
    n = max(positives, 1)
    cls_loss = torch.stack(cls_terms).sum() / n
    box_loss = torch.stack(box_terms).sum() / n if box_terms else torch.zeros(())
    return cls_loss + box_weight * box_loss, box_loss.detach(), cls_loss.detach()
