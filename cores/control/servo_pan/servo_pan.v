// SPDX-License-Identifier: MIT
// servo_pan: keeps a turret camera pointed at its object, one step per frame.
//
// Each result turns the servo by DIRECTION * K_PAN * c microseconds of pulse width, c being centroid_offset's
// signed offset (-7 .. +7, 0 centred), so the turn is proportional to how far the object is from the centre.
// The position is clamped to CENTER_US - RANGE_US .. CENTER_US + RANGE_US (the servo's -90 .. +90 degrees) and
// stays at a limit until the object pulls it back. When the object is lost (centroid 0) the servo holds, or,
// with SEARCH_US > 0, sweeps SEARCH_US per frame, first toward the side the object was last moving to,
// reversing at each limit, until the object is seen again.
//
// Parameters
//   CENTER_US, RANGE_US  pulse width of the centre and of +-90 degrees around it, in microseconds: RANGE_US 1 ..
//                        CENTER_US - 1 (a pulse never shorter than 1 us), CENTER_US + RANGE_US at most 65535.
//   K_PAN                microseconds per frame per unit of c.
//   DIRECTION            +1 when a larger pulse turns the camera toward the right of its image, else -1.
//   SEARCH_US            search sweep per frame while the object is lost; 0 holds still. K_PAN and SEARCH_US are
//                        0 .. RANGE_US.
// Output: servo_us, the pulse width for the GoPiGo3's SET_SERVO; servo_valid pulses on the 2nd clock edge
// after the one that samples result_valid. Reset (synchronous): centred, sweep toward the right.
`default_nettype none

module servo_pan #(
    parameter integer CENTER_US = 1500,
    parameter integer RANGE_US  = 500,
    parameter integer K_PAN     = 8,
    parameter integer DIRECTION = 1,
    parameter integer SEARCH_US = 0
) (
    input  wire        clk,
    input  wire        rst,
    input  wire        result_valid,
    input  wire [7:0]  centroid,
    output reg  [15:0] servo_us,
    output reg         servo_valid
);

    localparam integer PW = 18;  // signed offset from the centre and a step beyond it
    localparam signed [PW-1:0] RANGE  = RANGE_US[PW-1:0];
    localparam integer GAIN_US = DIRECTION * K_PAN;
    localparam signed [PW-1:0] GAIN   = GAIN_US[PW-1:0];
    localparam signed [PW-1:0] SEARCH = SEARCH_US[PW-1:0];
    localparam [15:0] CENTER = CENTER_US[15:0];

    generate
        if (RANGE_US < 1 || RANGE_US >= CENTER_US || CENTER_US + RANGE_US > 65535) begin : range_out_of_range
            $error("servo_pan: RANGE_US must be 1 .. CENTER_US - 1, and CENTER_US + RANGE_US at most 65535");
        end
        if (DIRECTION != 1 && DIRECTION != -1) begin : direction_not_a_sign
            $error("servo_pan: DIRECTION is 1 or -1");
        end
        if (K_PAN < 0 || K_PAN > RANGE_US || SEARCH_US < 0 || SEARCH_US > RANGE_US) begin : step_out_of_range
            $error("servo_pan: K_PAN and SEARCH_US must be 0 .. RANGE_US");
        end
    endgenerate

    wire signed [4:0] offset;
    centroid_offset to_offset (.centroid(centroid), .offset(offset));

    reg signed [PW-1:0] position;  // pulse width minus CENTER_US
    reg                 sweep_right;
    reg                 moved;

    wire seen = (centroid != 8'd0);
    wire signed [PW-1:0] track_step = GAIN * {{(PW - 5){offset[4]}}, offset};
    wire signed [PW-1:0] search_step = sweep_right ? SEARCH : -SEARCH;
    wire signed [PW-1:0] target = position + (seen ? track_step : search_step);

    always @(posedge clk) begin
        if (rst) begin
            position    <= {PW{1'b0}};
            sweep_right <= 1'b1;
            moved       <= 1'b0;
            servo_us    <= CENTER;
            servo_valid <= 1'b0;
        end else begin
            moved       <= result_valid;
            servo_valid <= moved;
            servo_us    <= CENTER + position[15:0];
            if (result_valid) begin
                if (target > RANGE) position <= RANGE;
                else if (target < -RANGE) position <= -RANGE;
                else position <= target;
                if (seen && track_step != 0) sweep_right <= (track_step > 0);
                else if (!seen && target > RANGE) sweep_right <= 1'b0;
                else if (!seen && target < -RANGE) sweep_right <= 1'b1;
            end
        end
    end

endmodule

`default_nettype wire
