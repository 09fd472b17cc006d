// SPDX-License-Identifier: MIT
// sys_clock (CrossLink-NX Evaluation Board, LIFCL-40): the system clock is the clock pin's, no PLL; the cameras'
// XCLK leaves through an ODDRX1 in the pin's IO logic (D0 = 1 while clk is high, D1 = 0), the Nexus way to
// forward a clock: nextpnr-nexus cannot route a global clock from its DCC to an ordinary output pad.
`default_nettype none

module sys_clock #(
    parameter integer IN_HZ  = 25_000_000,
    parameter integer OUT_HZ = 25_000_000
) (
    input  wire clk_in,
    output wire clk_sys,
    output wire clk_cam,  // to the cam_xclk pin only: it comes out of the pin's ODDRX1
    output wire locked
);

    generate
        if (IN_HZ != OUT_HZ) begin : no_pll
            initial $fatal(1, "sys_clock (CrossLink-NX, no PLL): IN_HZ must equal OUT_HZ");
        end
    endgenerate

    assign clk_sys = clk_in;
    assign locked  = 1'b1;
    ODDRX1 xclk (.SCLK(clk_in), .RST(1'b0), .D0(1'b1), .D1(1'b0), .Q(clk_cam));

endmodule

`default_nettype wire
