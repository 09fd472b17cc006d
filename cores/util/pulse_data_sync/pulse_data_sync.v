// SPDX-License-Identifier: MIT
// pulse_data_sync: carries a pulse and the data that came with it into another clock domain.
//
// The source toggles a flag on each src_valid; the flag crosses through two flip-flops, and on its change
// the destination samples src_data and pulses dst_valid. Safe when src_data stays unchanged from
// src_valid until 4 destination clock edges later and pulses are at least that far apart: true of
// once-per-frame detection results, which hold for a whole frame.
//
// Parameters: BITS, the width of the data (at least 1).
// Reset: each side has its own synchronous reset; reset both together (a source reset alone flips the
// toggle back, which the destination would take for a pulse). After both, dst_valid is low, dst_data zero.
`default_nettype none

module pulse_data_sync #(
    parameter integer BITS = 8
) (
    input  wire            src_clk,
    input  wire            src_rst,
    input  wire            src_valid,
    input  wire [BITS-1:0] src_data,
    input  wire            dst_clk,
    input  wire            dst_rst,
    output reg             dst_valid,
    output reg  [BITS-1:0] dst_data
);

    generate
        if (BITS < 1) begin : bits_out_of_range
            $error("pulse_data_sync: BITS must be at least 1");
        end
    endgenerate

    reg src_toggle;
    always @(posedge src_clk) begin
        if (src_rst) src_toggle <= 1'b0;
        else if (src_valid) src_toggle <= ~src_toggle;
    end

    reg [2:0] dst_sync;  // two synchronizing stages, then the previous value for the edge
    always @(posedge dst_clk) begin
        if (dst_rst) begin
            dst_sync  <= 3'b000;
            dst_valid <= 1'b0;
            dst_data  <= {BITS{1'b0}};
        end else begin
            dst_sync  <= {dst_sync[1:0], src_toggle};
            dst_valid <= dst_sync[2] ^ dst_sync[1];
            if (dst_sync[2] ^ dst_sync[1]) dst_data <= src_data;
        end
    end

endmodule

`default_nettype wire
