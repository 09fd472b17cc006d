# Cyclone 10 LP 10CL080YF484I7G, as in the published Table 4. No public board file carries this part, so this
# target is for the resource comparison: pins are left to the fitter, and the 25 MHz system clock comes in on clk
# directly (no PLL). The camera clocks are 25 MHz and asynchronous to it.
create_clock -name clk -period 40.000 [get_ports {clk}]
create_clock -name cam_pclk0 -period 40.000 [get_ports {cam_pclk[0]}]
create_clock -name cam_pclk1 -period 40.000 [get_ports {cam_pclk[1]}]
create_clock -name cam_pclk2 -period 40.000 [get_ports {cam_pclk[2]}]
set_clock_groups -asynchronous -group {clk} -group {cam_pclk0} -group {cam_pclk1} -group {cam_pclk2}
derive_clock_uncertainty
