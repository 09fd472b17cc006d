// SPDX-License-Identifier: MIT
// uart_rx_bench: uart_rx with its clock (CLK_HZ) made by the bench, a delay loop Verilator runs without a callback
// into the test at every edge: a 9600-baud byte at 25 MHz is 26,000 clock cycles. Test-side only.
`default_nettype none

module uart_rx_bench #(
    parameter integer CLK_HZ = 12_000_000,
    parameter integer BAUD   = 115_200
) (
    output reg        clk,
    input  wire       rst,
    input  wire       rx,
    output wire [7:0] data,
    output wire       valid,
    output wire       error
);

    initial clk = 1'b0;
    always #(5.0e8 / CLK_HZ) clk = !clk;  // half a period in ns (the runner's time unit), kept to the ps

    uart_rx #(.CLK_HZ(CLK_HZ), .BAUD(BAUD)) dut (
        .clk(clk), .rst(rst), .rx(rx), .data(data), .valid(valid), .error(error)
    );

endmodule
