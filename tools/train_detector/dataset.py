"""A `scorpion synth` set in memory, letterboxed the way YoloDetector letterboxes a frame."""

import os

import numpy as np
import torch
import torch.nn.functional as F

try:
    from PIL import Image
except ImportError as e:  # the training needs Debian's python3-pil to read the PNGs
    raise SystemExit("train_detector: PIL is missing; install it with apt-get install python3-pil") from e

PAD_VALUE = 114  # Ultralytics' grey, which YoloDetector pads with for this layout


def read_classes(folder):
    with open(os.path.join(folder, "classes.txt")) as f:
        return [line.strip() for line in f if line.strip()]


def letterbox_geometry(src_w, src_h, dst_w, dst_h):
    """Scale, resized size and centred padding, rounded as Letterbox::fit rounds them."""
    scale = min(dst_w / src_w, dst_h / src_h)
    rw = min(max(int(np.floor(src_w * scale + 0.5)), 1), dst_w)
    rh = min(max(int(np.floor(src_h * scale + 0.5)), 1), dst_h)
    return scale, rw, rh, (dst_w - rw) // 2, (dst_h - rh) // 2


def letterbox(rgb, width, height):
    """uint8 HxWx3 -> uint8 3xHxW tensor; bilinear without antialiasing, as cv::INTER_LINEAR."""
    h, w = rgb.shape[:2]
    scale, rw, rh, px, py = letterbox_geometry(w, h, width, height)
    x = torch.from_numpy(rgb).permute(2, 0, 1).float().unsqueeze(0)
    if (rw, rh) != (w, h):
        x = F.interpolate(x, size=(rh, rw), mode="bilinear", align_corners=False)
    out = torch.full((3, height, width), float(PAD_VALUE))
    out[:, py : py + rh, px : px + rw] = x[0]
    return out.round().clamp(0, 255).to(torch.uint8), (scale, px, py)


def read_labels(path, w, h, scale, px, py):
    """YOLO label lines -> [n, 5] (class, x1, y1, x2, y2 in network px)."""
    rows = []
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                p = line.split()
                if len(p) != 5:
                    continue
                c, cx, cy, bw, bh = int(p[0]), *map(float, p[1:])
                x1, x2 = (cx - bw / 2) * w, (cx + bw / 2) * w
                y1, y2 = (cy - bh / 2) * h, (cy + bh / 2) * h
                rows.append([c, x1 * scale + px, y1 * scale + py, x2 * scale + px, y2 * scale + py])
    return torch.tensor(rows, dtype=torch.float32).reshape(-1, 5)


class SynthSet:
    """Every image of one or more synth folders (same classes), letterboxed once, in memory."""

    def __init__(self, folders, width, height, limit=None, log=print):
        self.classes = read_classes(folders[0])
        images, labels = [], []
        for folder in folders:
            if read_classes(folder) != self.classes:
                raise SystemExit(f"train_detector: {folder} has other classes than {folders[0]}")
            got = self._read(folder, width, height, log)
            images += got[0]
            labels += got[1]
        if limit is not None:
            images, labels = images[:limit], labels[:limit]
        if not images:
            raise SystemExit(f"train_detector: no images in {folders}")
        self.images = torch.stack(images)
        self.labels = labels

    @staticmethod
    def _read(folder, width, height, log):
        """One folder's images and labels, from its cache when an earlier run made one (reading
        the PNGs is most of the start-up)."""
        cache = os.path.join(folder, f"letterboxed_{width}x{height}.pt")
        names = sorted(os.listdir(os.path.join(folder, "images")))
        if os.path.exists(cache):
            got = torch.load(cache)
            if got["names"] == names:
                return list(got["images"]), got["labels"]
        images, labels = [], []
        for i, name in enumerate(names):
            rgb = np.array(Image.open(os.path.join(folder, "images", name)).convert("RGB"))
            img, (scale, px, py) = letterbox(rgb, width, height)
            stem = os.path.splitext(name)[0]
            lab = read_labels(os.path.join(folder, "labels", stem + ".txt"),
                              rgb.shape[1], rgb.shape[0], scale, px, py)
            images.append(img)
            labels.append(lab)
            if (i + 1) % 500 == 0:
                log(f"  read {i + 1} of {len(names)} in {folder}")
        torch.save({"names": names, "images": torch.stack(images), "labels": labels}, cache)
        return images, labels

    def __len__(self):
        return len(self.labels)

    def batch(self, index, generator, augment):
        """Float RGB 0-1 batch and its labels (list of [n, 5]); flips, colour gains and haze if augment."""
        x = self.images[index].float() / 255
        labels = [self.labels[i].clone() for i in index.tolist()]
        if augment:
            b, _, _, w = x.shape
            flip = torch.rand(b, generator=generator) < 0.5
            x[flip] = x[flip].flip(-1)
            for k in torch.nonzero(flip).flatten().tolist():
                lab = labels[k]
                lab[:, 1], lab[:, 3] = w - lab[:, 3], w - lab[:, 1]
            # Water colour and light vary: a gain per channel and an overall one.
            gain = 0.8 + 0.4 * torch.rand(b, 3, 1, 1, generator=generator)
            gain *= 0.75 + 0.5 * torch.rand(b, 1, 1, 1, generator=generator)
            x = x * gain
            # Murkier water than the renders drew: blend half the images towards a water colour.
            haze = 0.35 * torch.rand(b, 1, 1, 1, generator=generator) * (torch.rand(b, 1, 1, 1, generator=generator) < 0.5)
            water = torch.tensor([0.1, 0.45, 0.45]).view(1, 3, 1, 1) * (0.6 + 0.8 * torch.rand(b, 3, 1, 1, generator=generator))
            x = (x * (1 - haze) + water * haze).clamp(0, 1)
        return x, labels
