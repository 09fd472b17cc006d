// SPDX-License-Identifier: MIT
// uart_rx: 8N1 serial receiver (idle high, start bit, 8 data bits LSB first, stop bit).
//
// The line passes two flip-flops (it is asynchronous to clk). A falling edge starts a byte; the start bit
// is checked again half a bit later, so a glitch shorter than half a bit is ignored; every bit is then
// sampled in its middle, one bit time (CLK_HZ / BAUD cycles) apart, which tolerates a few percent of rate
// error. A low stop bit is a framing error: error pulses, the byte is dropped, and the receiver waits for
// the line to go high before the next start.
//
// Parameters: CLK_HZ (frequency of clk), BAUD (bits per second); CLK_HZ / BAUD must be at least 40: the bit time
// is counted in whole clocks, and at 40 or more the rounding costs at most 2.5 % of the 5 % an 8N1 frame tolerates.
// Outputs: valid pulses for one cycle with data; error pulses on a framing error.
// Reset (synchronous): idle, outputs low, the synchronizer at the idle level (high).
`default_nettype none

module uart_rx #(
    parameter integer CLK_HZ = 12_000_000,
    parameter integer BAUD   = 115_200
) (
    input  wire       clk,
    input  wire       rst,
    input  wire       rx,
    output reg  [7:0] data,
    output reg        valid,
    output reg        error
);

    localparam integer BIT = CLK_HZ / BAUD;
    localparam integer CW  = $clog2(BIT + 1);
    localparam [1:0] IDLE = 2'd0, START = 2'd1, BITS = 2'd2, STOP = 2'd3;

    generate
        if (BAUD < 1 || CLK_HZ < 40 * BAUD) begin : baud_out_of_range
            $error("uart_rx: CLK_HZ / BAUD must be at least 40");
        end
    endgenerate

    reg [1:0] sync;
    wire      line = sync[1];
    always @(posedge clk) begin
        if (rst) sync <= 2'b11;
        else sync <= {sync[0], rx};
    end

    reg [1:0]    state;
    reg [CW-1:0] wait_count;
    reg [2:0]    bit_index;
    reg [7:0]    shift;
    reg          wait_high;  // after a framing error: the line must be idle before the next start

    always @(posedge clk) begin
        if (rst) begin
            state      <= IDLE;
            wait_count <= {CW{1'b0}};
            bit_index  <= 3'd0;
            shift      <= 8'd0;
            wait_high  <= 1'b0;
            data       <= 8'd0;
            valid      <= 1'b0;
            error      <= 1'b0;
        end else begin
            valid <= 1'b0;
            error <= 1'b0;
            case (state)
                IDLE: begin
                    if (line) wait_high <= 1'b0;
                    if (!line && !wait_high) begin
                        state      <= START;
                        wait_count <= BIT[CW-1:0] / 2;
                    end
                end
                START:
                    if (wait_count != 0) begin
                        wait_count <= wait_count - 1'b1;
                    end else if (!line) begin  // still low half a bit later: a real start bit
                        state      <= BITS;
                        wait_count <= BIT[CW-1:0] - 1'b1;
                        bit_index  <= 3'd0;
                    end else begin
                        state <= IDLE;
                    end
                BITS:
                    if (wait_count != 0) begin
                        wait_count <= wait_count - 1'b1;
                    end else begin
                        shift      <= {line, shift[7:1]};
                        wait_count <= BIT[CW-1:0] - 1'b1;
                        if (bit_index == 3'd7) state <= STOP;
                        bit_index  <= bit_index + 3'd1;
                    end
                default:  // STOP
                    if (wait_count != 0) begin
                        wait_count <= wait_count - 1'b1;
                    end else begin
                        state <= IDLE;
                        if (line) begin
                            data  <= shift;
                            valid <= 1'b1;
                        end else begin
                            error     <= 1'b1;
                            wait_high <= 1'b1;
                        end
                    end
            endcase
        end
    end

endmodule

`default_nettype wire
