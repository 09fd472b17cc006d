// SPDX-License-Identifier: MIT
// angle_rx_bench: angle_rx with its clock (CLK_HZ) made by the bench, a delay loop Verilator runs without a
// callback into the test at every edge (a stream of 240 samples is millions of clock cycles). Test-side only.
`default_nettype none

module angle_rx_bench #(
    parameter integer CLK_HZ = 12_000_000,
    parameter integer BAUD   = 115_200
) (
    output reg        clk,
    input  wire       rst,
    input  wire       rx,
    output wire [7:0] angle_int,
    output wire [6:0] angle_dec,
    output wire       angle_valid,
    output wire       dropped
);

    initial clk = 1'b0;
    always #(5.0e8 / CLK_HZ) clk = !clk;  // half a period in ns (the runner's time unit), kept to the ps

    angle_rx #(.CLK_HZ(CLK_HZ), .BAUD(BAUD)) dut (
        .clk(clk), .rst(rst), .rx(rx), .angle_int(angle_int), .angle_dec(angle_dec), .angle_valid(angle_valid),
        .dropped(dropped)
    );

endmodule
