// SPDX-License-Identifier: MIT
// sccb_master: one SCCB 3-phase write (the OV7670's I2C-like configuration bus).
//
// A write is: start (SIOD falls while SIOC is high), three 9-bit phases - the device ID, the register
// address, the value, each MSB first followed by a "don't care" bit during which SIOD is released -
// and stop (SIOD rises while SIOC is high). SIOD only changes while SIOC is low. At 100 kHz this keeps
// the standard-mode I2C times SCCB devices expect: SIOC low and high 5 us, start hold and stop setup 5 us,
// data a quarter period (2.5 us) after SIOC falls and before it rises, 5 us bus free between writes.
// Each bit takes four quarter periods of CLK_HZ / (4 * SCCB_HZ) clock cycles: SIOC falls, SIOD takes
// the bit a quarter later (hold time after the fall), SIOC rises a quarter later still (setup), holds. Both lines are open-drain: *_low = 1 drives the line low, 0 releases it to
// the pull-up; the outputs are registered.
//
// Parameters
//   CLK_HZ   frequency of clk.
//   SCCB_HZ  SIOC rate (default 100 kHz, the SCCB maximum): 1 .. 100_000, and CLK_HZ at least 4 x SCCB_HZ (a
//            bit takes four quarters of whole clocks).
//
// Interface: start (one cycle, while !busy) latches id, address and value; busy is high until the stop
// completes; done pulses once at the end.
// Reset (synchronous): the bus is released (idle high) and nothing is sent.
`default_nettype none

module sccb_master #(
    parameter integer CLK_HZ  = 25_000_000,
    parameter integer SCCB_HZ = 100_000
) (
    input  wire       clk,
    input  wire       rst,
    input  wire       start,
    input  wire [7:0] id,
    input  wire [7:0] address,
    input  wire [7:0] value,
    output reg        busy,
    output reg        done,
    output reg        sioc_low,
    output reg        siod_low
);

    localparam integer QUARTER    = (CLK_HZ / (4 * SCCB_HZ)) < 1 ? 1 : CLK_HZ / (4 * SCCB_HZ);
    localparam integer QW         = $clog2(QUARTER + 1);
    localparam integer STOP       = 4 + 27 * 4;      // start and 27 bits, four quarters each; then the stop:
    localparam integer STEPS      = STOP + 6;        // six quarters, so SIOC is high 2 before SIOD rises
    localparam integer STEP_WIDTH = $clog2(STEPS + 1);

    generate
        if (SCCB_HZ < 1 || SCCB_HZ > 100_000) begin : rate_out_of_range
            $error("sccb_master: SCCB_HZ must be 1 .. 100000 (the SCCB maximum)");
        end
        if (CLK_HZ < 4 * SCCB_HZ) begin : clock_too_slow
            $error("sccb_master: CLK_HZ must be at least 4 x SCCB_HZ");
        end
    endgenerate

    reg [QW-1:0]         quarter_count;
    reg [STEP_WIDTH-1:0] step;
    reg [26:0]           bits;  // {id, X, address, X, value, X}, X = 1: released

    wire [STEP_WIDTH-1:0] bit_index = (step - 4) >> 2;   // valid in the bit phases
    wire [1:0]            quarter   = step[1:0];
    wire                  in_start  = {{(32 - STEP_WIDTH){1'b0}}, step} < 4;
    wire                  in_stop   = {{(32 - STEP_WIDTH){1'b0}}, step} >= STOP;
    wire [STEP_WIDTH-1:0] stop_q    = step - STOP[STEP_WIDTH-1:0];

    always @(posedge clk) begin
        if (rst) begin
            busy          <= 1'b0;
            done          <= 1'b0;
            sioc_low      <= 1'b0;
            siod_low      <= 1'b0;
            quarter_count <= {QW{1'b0}};
            step          <= {STEP_WIDTH{1'b0}};
            bits          <= 27'd0;
        end else begin
            done <= 1'b0;
            if (!busy) begin
                sioc_low <= 1'b0;
                siod_low <= 1'b0;
                if (start) begin
                    busy          <= 1'b1;
                    bits          <= {id, 1'b1, address, 1'b1, value, 1'b1};
                    step          <= {STEP_WIDTH{1'b0}};
                    quarter_count <= {QW{1'b0}};
                end
            end else begin
                // The lines for this step: set at its first cycle, held for a quarter period.
                if (in_start) begin
                    sioc_low <= (quarter == 2'd3);       // high, high, high, then low
                    siod_low <= (quarter != 2'd0);       // released, then the start condition
                end else if (in_stop) begin
                    // SIOC: low, low, then high; SIOD: as is, low, low, low, then released (the stop).
                    sioc_low <= (stop_q < 2);
                    if (stop_q != 0) siod_low <= (stop_q < 4);
                end else begin
                    sioc_low <= (quarter < 2'd2);        // low, low, high, high
                    if (quarter == 2'd1) siod_low <= !bits[26 - bit_index];
                end
                if ({{(32 - QW){1'b0}}, quarter_count} == QUARTER - 1) begin
                    quarter_count <= {QW{1'b0}};
                    if ({{(32 - STEP_WIDTH){1'b0}}, step} == STEPS - 1) begin
                        busy <= 1'b0;
                        done <= 1'b1;
                    end else begin
                        step <= step + 1'b1;
                    end
                end else begin
                    quarter_count <= quarter_count + 1'b1;
                end
            end
        end
    end

endmodule

`default_nettype wire
