"""moorlab's simulation engine: pure, vectorised numpy/scipy computation.

No web or database imports, no global random state, no I/O outside ``io`` (the readers of
hydrodynamic file formats). Sub-packages by concern: ``environment`` (wave spectra and
realisations, wind, dispersion), ``hydro`` (hydrodynamic databases, hull meshes, the Capytaine
runs), ``loads`` (current, wind, wave drift, drift damping, line damping), ``mooring``
(catenary lines, mooring systems, equilibrium, tables), ``vessel`` (rigid-body inertia),
``solver`` (the time domain and decay), ``post`` (statistics, extremes, spectra, design checks),
``io`` (WAMIT, Capytaine, GDF and npz files), and ``channels`` (the output channel names).

Conventions (physics brief): earth frame O-XYZ with Z up and the origin at the mean free surface;
body frame x forward, y to port, z up; heading psi from X to x, anticlockwise positive. SI units,
angles in radians.
"""
