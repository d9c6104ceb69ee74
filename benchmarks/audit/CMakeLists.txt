# The audit of the peers' isosurfaces (README.md): tptd_audit_dump_volume writes any volume tptd
# reads (or a synthetic one) as the .nrrd/.vti tptd writes, so that peer_meshes.py sees exactly
# the samples, spacing and origin that `tptd isosurface` sees.
add_executable(tptd_audit_dump_volume dump_volume.cpp)
target_link_libraries(tptd_audit_dump_volume PRIVATE tptd_volume tptd_io tptd_core)
