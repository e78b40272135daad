"""Reading and writing RGB float32 OpenEXR images (top row first), as PointGI writes them."""
import numpy as np


def read(path):
    """HxWx3 float32 linear RGB, top row first."""
    import OpenEXR
    with OpenEXR.File(str(path)) as f:
        ch = f.channels()
        if "RGB" in ch:
            img = ch["RGB"].pixels
        elif "RGBA" in ch:
            img = ch["RGBA"].pixels[..., :3]
        else:
            img = np.stack([ch[c].pixels for c in "RGB"], axis=-1)
    img = np.asarray(img, dtype=np.float32)
    if img.ndim == 2:
        img = np.repeat(img[..., None], 3, axis=-1)
    return img


def write(path, img):
    """Writes an HxWx3 (or HxW) float image as RGB float32, ZIP compressed."""
    import OpenEXR
    img = np.ascontiguousarray(img, dtype=np.float32)
    if img.ndim == 2:
        img = np.ascontiguousarray(np.repeat(img[..., None], 3, axis=-1))
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    with OpenEXR.File(header, {"RGB": img}) as f:
        f.write(str(path))
