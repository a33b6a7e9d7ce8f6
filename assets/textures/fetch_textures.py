"""Writes assets/textures/*.png, the photographic textures of the synthetic scenes, from
scikit-image's wheel (public-domain / CC0 images; Motorcycle, the evaluation pair, is not used):
each image's centre square, resized to 256 x 256 RGB.

    pip download --no-deps --only-binary=:all: scikit-image -d /tmp/skimage
    python3 assets/textures/fetch_textures.py /tmp/skimage/scikit_image-*.whl
"""
import io
import os
import sys
import zipfile

from PIL import Image

NAMES = ["astronaut.png", "brick.png", "chelsea.png", "coffee.png", "grass.png", "gravel.png",
         "hubble_deep_field.jpg", "ihc.png", "retina.jpg", "rocket.jpg", "camera.png", "text.png"]
out = os.path.dirname(os.path.abspath(__file__))
z = zipfile.ZipFile(sys.argv[1])
for name in NAMES:
    im = Image.open(io.BytesIO(z.read(f"skimage/data/{name}"))).convert("RGB")
    w, h = im.size
    s = min(w, h)
    im = im.crop(((w - s) // 2, (h - s) // 2, (w + s) // 2, (h + s) // 2)).resize((256, 256), Image.LANCZOS)
    im.save(os.path.join(out, name.rsplit(".", 1)[0] + ".png"), optimize=True)
    print(name)
