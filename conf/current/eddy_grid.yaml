# A breathing eddy read from a grid (conf/current/eddy_grid.nc, made by
# examples/13_current_grid.py): bilinear in space, linear in time, wrapped every 60 s.
eddy_grid:
  kind: grid
  file: eddy_grid.nc             # a .nc (CF names, or u and v) or .npz; relative to the working
                                 # folder, else to conf/current/
  time: periodic                 # clamp | periodic (period = last time - first time)
