"""The detector: a light conv backbone, a top-down fusion of stride 16 into stride 8 (an FPN of
two levels) and an anchor-free head on both.

Each cell predicts a box (centre offset and size) and one score per class, YOLOv8's way (no
objectness: the class scores are trained towards the box's IoU, so a score also ranks quality).
Stride 8 sees the small objects (a distant bottle is 5-15 px at 416x256); the fusion gives its
cells the context of stride 16's wider receptive field (a long pipe, the seabed around a bottle).
"""

import torch
from torch import nn

STRIDES = (8, 16)
# The centre may move +-1.5 strides from its cell; a side may reach SIZE_RANGE strides.
CENTRE_RANGE = 3.0
SIZE_RANGE = 32.0


def conv(c_in, c_out, stride=1, k=3, pad=None):
    return nn.Sequential(
        nn.Conv2d(c_in, c_out, k, stride, k // 2 if pad is None else pad, bias=False),
        nn.BatchNorm2d(c_out),
        nn.SiLU(inplace=True),
    )


class Detector(nn.Module):
    def __init__(self, classes, width=32):
        super().__init__()
        w = width
        self.classes = classes
        # A patchify stem straight to /4 (a 4x4 conv of stride 4): full-size layers cost most of
        # a step's time for what little they add at the objects' sizes.
        self.stem = nn.Sequential(
            conv(3, w, 4, k=4, pad=0),  # /4
            conv(w, w),
            conv(w, 2 * w, 2),  # /8
            conv(2 * w, 2 * w),
            conv(2 * w, 2 * w),
        )
        self.down = nn.Sequential(conv(2 * w, 4 * w, 2), conv(4 * w, 4 * w), conv(4 * w, 4 * w))  # /16
        # Top-down: stride 16 projected to stride 8's width, upsampled (nearest) and added.
        self.up = nn.Sequential(nn.Conv2d(4 * w, 2 * w, 1, bias=False), nn.BatchNorm2d(2 * w),
                                nn.Upsample(scale_factor=2, mode="nearest"))
        outs = 4 + classes
        self.head8 = nn.Sequential(conv(2 * w, 2 * w), nn.Conv2d(2 * w, outs, 1))
        self.head16 = nn.Sequential(conv(4 * w, 2 * w), nn.Conv2d(2 * w, outs, 1))
        for head in (self.head8, self.head16):
            # Start with low scores everywhere (about 1 %): most cells hold nothing.
            nn.init.constant_(head[-1].bias[4:], -4.6)

    def forward(self, x):
        """Raw outputs per stride: [B, 4+nc, H, W] each."""
        c8 = self.stem(x)
        c16 = self.down(c8)
        p8 = torch.nn.functional.silu(c8 + self.up(c16))
        return [self.head8(p8), self.head16(c16)]


def grid(h, w, stride, device=None):
    """Cell centres in input px, [H*W] each for x and y."""
    ys, xs = torch.meshgrid(
        torch.arange(h, device=device, dtype=torch.float32),
        torch.arange(w, device=device, dtype=torch.float32),
        indexing="ij",
    )
    return ((xs + 0.5) * stride).reshape(-1), ((ys + 0.5) * stride).reshape(-1)


def decode(raw, stride):
    """[B, 4+nc, H, W] raw -> boxes [B, HW, 4] as cx, cy, w, h (input px), logits [B, HW, nc]."""
    b, c, h, w = raw.shape
    gx, gy = grid(h, w, stride, raw.device)
    flat = raw.reshape(b, c, h * w)
    s = torch.sigmoid(flat[:, :4])
    cx = gx + (s[:, 0] - 0.5) * CENTRE_RANGE * stride
    cy = gy + (s[:, 1] - 0.5) * CENTRE_RANGE * stride
    bw = s[:, 2] * s[:, 2] * SIZE_RANGE * stride
    bh = s[:, 3] * s[:, 3] * SIZE_RANGE * stride
    boxes = torch.stack([cx, cy, bw, bh], dim=-1)
    return boxes, flat[:, 4:].transpose(1, 2)


class Exported(nn.Module):
    """The graph shipped: [1, 4+nc, N] with xywh in input px and sigmoid class scores
    (the Ultralytics layout), the decode done with Sigmoid, Mul, Add, Reshape and Concat only so
    OpenCV 4.6's dnn loads it."""

    def __init__(self, net, width, height):
        super().__init__()
        self.net = net
        nc = net.classes
        for i, stride in enumerate(STRIDES):
            h, w = height // stride, width // stride
            gx, gy = grid(h, w, stride)
            n = h * w
            lin = torch.zeros(1, 4 + nc, n)
            sq = torch.zeros(1, 4 + nc, n)
            off = torch.zeros(1, 4 + nc, n)
            lin[0, 0] = CENTRE_RANGE * stride
            lin[0, 1] = CENTRE_RANGE * stride
            lin[0, 4:] = 1
            sq[0, 2] = SIZE_RANGE * stride
            sq[0, 3] = SIZE_RANGE * stride
            off[0, 0] = gx - 0.5 * CENTRE_RANGE * stride
            off[0, 1] = gy - 0.5 * CENTRE_RANGE * stride
            self.register_buffer(f"lin{i}", lin)
            self.register_buffer(f"sq{i}", sq)
            self.register_buffer(f"off{i}", off)
        self.shapes = [(4 + nc, (height // s) * (width // s)) for s in STRIDES]

    def forward(self, x):
        outs = []
        for i, raw in enumerate(self.net(x)):
            c, n = self.shapes[i]
            s = torch.sigmoid(raw).reshape(1, c, n)
            outs.append(s * getattr(self, f"lin{i}") + s * s * getattr(self, f"sq{i}") + getattr(self, f"off{i}"))
        return torch.cat(outs, dim=2)
