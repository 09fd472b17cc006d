# Lattice Diamond: build the ULX3S project with Diamond's predefined "Area" strategy, as the published Table 2
# did. Sourced by the project script edalize writes (fusesoc run --setup --target ulx3s_diamond ...).
prj_strgy set Area
