# python3 vtkfx_x_grab.py X Y WIDTH HEIGHT OUT.png: a rectangle of the X screen ($DISPLAY) as an
# RGB PNG, through Xlib's XGetImage (ctypes) and zlib: no packages beyond libX11 and Python.
import ctypes
import ctypes.util
import os
import struct
import sys
import zlib

x, y, width, height = (int(v) for v in sys.argv[1:5])
out = sys.argv[5]
xlib = ctypes.CDLL(ctypes.util.find_library("X11") or "libX11.so.6")
xlib.XOpenDisplay.restype = ctypes.c_void_p
xlib.XOpenDisplay.argtypes = [ctypes.c_char_p]
xlib.XDefaultRootWindow.restype = ctypes.c_ulong
xlib.XDefaultRootWindow.argtypes = [ctypes.c_void_p]
xlib.XGetImage.restype = ctypes.c_void_p
xlib.XGetImage.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_int,
                           ctypes.c_uint, ctypes.c_uint, ctypes.c_ulong, ctypes.c_int]
xlib.XGetPixel.restype = ctypes.c_ulong
xlib.XGetPixel.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int]


class XImage(ctypes.Structure):
    # the leading fields of Xlib's XImage, up to the pixel data and its layout
    _fields_ = [("width", ctypes.c_int), ("height", ctypes.c_int), ("xoffset", ctypes.c_int),
                ("format", ctypes.c_int), ("data", ctypes.POINTER(ctypes.c_ubyte)),
                ("byte_order", ctypes.c_int), ("bitmap_unit", ctypes.c_int),
                ("bitmap_bit_order", ctypes.c_int), ("bitmap_pad", ctypes.c_int),
                ("depth", ctypes.c_int), ("bytes_per_line", ctypes.c_int),
                ("bits_per_pixel", ctypes.c_int)]


display = xlib.XOpenDisplay(None)
if not display:
    sys.exit("vtkfx_x_grab: cannot open the display %s" % os.environ.get("DISPLAY"))
ZPixmap = 2
image = xlib.XGetImage(display, xlib.XDefaultRootWindow(display), x, y, width, height,
                       0xFFFFFFFF, ZPixmap)
if not image:
    sys.exit("vtkfx_x_grab: XGetImage failed")
header = XImage.from_address(image)
if header.bits_per_pixel != 32:
    sys.exit("vtkfx_x_grab: %d bits a pixel (32 expected)" % header.bits_per_pixel)
raw = ctypes.string_at(header.data, header.bytes_per_line * height)
rows = bytearray()
for j in range(height):
    line = raw[j * header.bytes_per_line: j * header.bytes_per_line + 4 * width]
    rows.append(0)  # no PNG filter
    # BGRX (little-endian TrueColor) to RGB
    rgb = bytearray(3 * width)
    rgb[0::3] = line[2::4]
    rgb[1::3] = line[1::4]
    rgb[2::3] = line[0::4]
    rows += rgb


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(
        ">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
png += chunk(b"IDAT", zlib.compress(bytes(rows), 9)) + chunk(b"IEND", b"")
with open(out + ".tmp", "wb") as f:
    f.write(png)
os.replace(out + ".tmp", out)
