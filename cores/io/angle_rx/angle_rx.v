// SPDX-License-Identifier: MIT
// angle_rx: the self-balancing robot's tilt angle from its serial line: an integer byte (0 .. 255) then a
// decimal byte (0 .. 100), raw binary, no separators, one pair per IMU sample.
//
// Framing is by silence: the two bytes of a sample come back to back and samples are far apart (the IMU
// is read at 100 to 200 Hz), so a byte that follows more than GAP_BYTES byte times of silence is an
// integer byte, and the byte right after it is its decimal byte. This resynchronizes after any lost or
// corrupted byte at the next sample: a decimal byte with no integer byte before it, a byte over 100 where
// a decimal byte belongs, a third byte, or a framing error drops the partial sample (dropped pulses), and
// nothing more is taken until a silence. The decimal byte's range alone could not tell the two bytes
// apart (integer bytes 0 .. 100 look the same), so it is only a check. After reset the receiver also
// waits for a silence, so it never starts in the middle of a sample.
//
// Parameters: CLK_HZ, BAUD (uart_rx), GAP_BYTES (silence that starts a sample, in 10-bit byte times;
// keep it under the sample period and over the spacing of the two bytes of a sample; at least 1).
// Outputs: angle_valid pulses for one cycle with angle_int and angle_dec, which then hold.
// Reset (synchronous): nothing held, outputs zero.
`default_nettype none

module angle_rx #(
    parameter integer CLK_HZ    = 12_000_000,
    parameter integer BAUD      = 115_200,
    parameter integer GAP_BYTES = 3
) (
    input  wire       clk,
    input  wire       rst,
    input  wire       rx,
    output reg  [7:0] angle_int,
    output reg  [6:0] angle_dec,
    output reg        angle_valid,
    output reg        dropped
);

    localparam integer GAP = GAP_BYTES * 10 * (CLK_HZ / BAUD);
    localparam integer QW  = $clog2(GAP + 1);

    generate
        if (GAP_BYTES < 1) begin : gap_out_of_range
            $error("angle_rx: GAP_BYTES must be at least 1");
        end
    endgenerate

    wire [7:0] byte_data;
    wire       byte_valid, byte_error;
    uart_rx #(.CLK_HZ(CLK_HZ), .BAUD(BAUD)) serial (
        .clk(clk), .rst(rst), .rx(rx), .data(byte_data), .valid(byte_valid), .error(byte_error)
    );

    reg [QW-1:0] quiet;     // cycles since the last byte or error, saturating at GAP
    reg          have_int;  // an integer byte is waiting for its decimal byte
    reg [7:0]    int_byte;
    wire         after_gap = (quiet == GAP[QW-1:0]);

    always @(posedge clk) begin
        if (rst) begin
            quiet       <= {QW{1'b0}};
            have_int    <= 1'b0;
            int_byte    <= 8'd0;
            angle_int   <= 8'd0;
            angle_dec   <= 7'd0;
            angle_valid <= 1'b0;
            dropped     <= 1'b0;
        end else begin
            angle_valid <= 1'b0;
            dropped     <= 1'b0;
            if (byte_valid || byte_error) quiet <= {QW{1'b0}};
            else if (!after_gap) quiet <= quiet + 1'b1;

            if (byte_error) begin
                have_int <= 1'b0;
                dropped  <= 1'b1;
            end else if (byte_valid) begin
                if (after_gap) begin
                    if (have_int) dropped <= 1'b1;  // the last integer byte never got its decimal byte
                    have_int <= 1'b1;
                    int_byte <= byte_data;
                end else if (have_int && byte_data <= 8'd100) begin
                    have_int    <= 1'b0;
                    angle_int   <= int_byte;
                    angle_dec   <= byte_data[6:0];
                    angle_valid <= 1'b1;
                end else begin
                    have_int <= 1'b0;
                    dropped  <= 1'b1;
                end
            end
        end
    end

endmodule

`default_nettype wire
