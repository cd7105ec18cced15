"""Write a current grid (NetCDF, CF names) that the sandbox reads with ``kind: grid``.

It samples an eddy that breathes: a Lamb-Oseen vortex centred at (2, 2) m, core radius 0.8 m,
whose peak speed swings between 0.02 and 0.06 m/s over a 60 s period, on a 0.1 m grid over
x in [0, 6] m and y in [0, 5] m (the multi and random tanks), every 15 s. This is the script
that made ``conf/current/eddy_grid.nc``:

    python examples/13_current_grid.py conf/current/eddy_grid.nc
"""

import math
import sys

import numpy as np
import xarray

from sandbox.physics import currents

x, y = np.linspace(0.0, 6.0, 61), np.linspace(0.0, 5.0, 51)
time = np.arange(0.0, 61.0, 15.0)
u = np.zeros((time.size, y.size, x.size), np.float32)
v = np.zeros_like(u)
points = np.stack(np.meshgrid(x, y), axis=-1).reshape(-1, 2)
for k, t in enumerate(time):
    peak = 0.04 + 0.02 * math.sin(2 * math.pi * t / 60.0)
    eddy = currents.combine([currents.Vortex((2.0, 2.0), 0.8, peak)], (0.0, 0.0, 6.0, 5.0))
    water = np.zeros((len(points), 5))
    currents.flow_all(eddy.rows, *eddy.grid, points, 0.0, water)
    u[k], v[k] = water[:, 0].reshape(y.size, x.size), water[:, 1].reshape(y.size, x.size)

east = {"standard_name": "eastward_sea_water_velocity", "units": "m s-1"}
north = {"standard_name": "northward_sea_water_velocity", "units": "m s-1"}
grid = xarray.Dataset(
    {"u": (("time", "y", "x"), u, east), "v": (("time", "y", "x"), v, north)},
    coords={
        "x": ("x", x, {"units": "m", "long_name": "tank x"}),
        "y": ("y", y, {"units": "m", "long_name": "tank y"}),
        "time": ("time", time, {"units": "s"}),
    },
    attrs={"title": "a breathing Lamb-Oseen eddy (examples/13_current_grid.py)"},
)  # fmt: skip
path = sys.argv[1] if len(sys.argv) > 1 else "eddy_grid.nc"
grid.to_netcdf(path, engine="scipy")  # NetCDF 3: read back without netCDF4 or h5netcdf
print(f"wrote {path}: {time.size} frames of {y.size} x {x.size}")
