// SPDX-License-Identifier: MIT
// ddr_out (ULX3S, ECP5): WIDTH double-data-rate outputs, one ODDRX1F each: pin k sends d[2k] while clk is high
// after its rising edge, then d[2k+1] (the primitive's D0 "first to be sent out", D1 second), so each pin carries
// two bits a clk cycle. The DVI link's lanes leave through it at 5 x the pixel clock; the pins' LVCMOS33D pairs
// (ulx3s.lpf) make the differential signals.
// d is registered once before the primitives, one clk edge of latency on every pin alike, so the placer can put
// that register beside the pads: left to feed the primitives directly, the serializer's own register was placed
// up to 53 columns away, a 3.6 ns route, and the 125 MHz link fell below twice its clock (236.9 MHz).
// Parameters: WIDTH (pins).
// Reset: none (the primitive's reset is tied off: the data it sends is the serializer's, from power-up).
`default_nettype none

module ddr_out #(
    parameter integer WIDTH = 4
) (
    input  wire               clk,
    input  wire [2*WIDTH-1:0] d,
    output wire [WIDTH-1:0]   q
);

    reg [2*WIDTH-1:0] held;
    always @(posedge clk) begin
        held <= d;
    end

    genvar k;
    generate
        for (k = 0; k < WIDTH; k = k + 1) begin : pin
            ODDRX1F ddr (.SCLK(clk), .RST(1'b0), .D0(held[2*k]), .D1(held[2*k+1]), .Q(q[k]));
        end
    endgenerate

endmodule

`default_nettype wire
