// SPDX-License-Identifier: MIT
// gopigo3_spi: drives a GoPiGo3 robot board over SPI with the bytes of the vendor's own driver (PyPI gopigo3
// 1.1.1), sending a command only when its value changed.
//
// Messages (one chip-select frame each, address ADDRESS, as the driver's spi_transfer_array sends them):
//   slot 0  set_motor_dps(MOTOR_LEFT, dps_left)    [ADDRESS, 14, 1, hi, lo] of 2 * dps (ticks per degree)
//   slot 1  set_motor_dps(MOTOR_RIGHT, dps_right)  [ADDRESS, 14, 2, hi, lo]
//   slot 2  set_motor_power(MOTOR_LEFT, pwm_left)  [ADDRESS, 10, 1, power]   (signed percent, -128 float)
//   slot 3  set_motor_power(MOTOR_RIGHT, pwm_right)[ADDRESS, 10, 2, power]
//   slot 4  set_servo(SERVO, servo_us)              [ADDRESS, 9, SERVO, hi, lo]
//   slot 5  set_led(led, red, green, blue)          [ADDRESS, 6, led, red, green, blue]
// ENABLE selects the slots an app uses (bit k = slot k): a follower sends speeds, not powers, since the
// board takes whichever came last. An enabled slot is due when its input differs from the value last sent,
// and once after reset (the board's state is unknown then). Due slots are served round robin, so a value
// changing every cycle cannot starve the others; a message carries the value its slot had when it started,
// and a change during the message makes the slot due again, so the latest value is always sent.
//
// SPI: mode 0 (SCK idles low, MOSI changes while SCK is low, the board samples on the rising edge), MSB
// first, 8-bit words, cs_n low for the whole message. SCK is CLK_HZ / (2 * ceil(CLK_HZ / (2 * SCK_HZ))), at
// most SCK_HZ; GUARD_US microseconds separate cs_n falling from the first SCK edge, the last SCK edge from cs_n
// rising, and one message from the next. All three outputs are registered. MISO is not read.
//
// Parameters: CLK_HZ, SCK_HZ (the driver uses 500 kHz; at most CLK_HZ / 2), GUARD_US, ADDRESS (8; one byte), SERVO
// (1 or 2), ENABLE.
// Reset (synchronous): cs_n high, SCK and MOSI low, every enabled slot due, the first message a guard time later.
`default_nettype none

module gopigo3_spi #(
    parameter integer CLK_HZ   = 25_000_000,
    parameter integer SCK_HZ   = 500_000,
    parameter integer GUARD_US = 10,
    parameter integer ADDRESS  = 8,
    parameter integer SERVO    = 1,
    parameter [5:0]   ENABLE   = 6'b110011
) (
    input  wire        clk,
    input  wire        rst,
    input  wire [15:0] dps_left,
    input  wire [15:0] dps_right,
    input  wire [7:0]  pwm_left,
    input  wire [7:0]  pwm_right,
    input  wire [15:0] servo_us,
    input  wire [7:0]  led,
    input  wire [7:0]  led_red,
    input  wire [7:0]  led_green,
    input  wire [7:0]  led_blue,
    output reg         sck,
    output reg         mosi,
    output reg         cs_n,
    output wire        busy
);

    generate
        if (SERVO != 1 && SERVO != 2) begin : servo_out_of_range
            $error("gopigo3_spi: SERVO is 1 or 2 (the GoPiGo3's servo ports)");
        end
        if (SCK_HZ < 1 || CLK_HZ < 2 * SCK_HZ) begin : sck_out_of_range
            $error("gopigo3_spi: SCK_HZ must be 1 .. CLK_HZ / 2");
        end
        if (ADDRESS < 0 || ADDRESS > 255) begin : address_out_of_range
            $error("gopigo3_spi: ADDRESS must be 0 .. 255 (one byte)");
        end
    endgenerate

    localparam integer HALF  = (CLK_HZ + 2 * SCK_HZ - 1) / (2 * SCK_HZ);  // cycles per SCK half, rounded up
    localparam integer GUARD = (CLK_HZ / 1000 * GUARD_US + 999) / 1000;  // cycles, rounded up; GUARD_US >= 1
    localparam integer TW    = $clog2((GUARD > HALF ? GUARD : HALF) + 1);
    localparam [7:0] ADDR = ADDRESS[7:0];
    localparam [7:0] SET_LED = 8'd6, SET_SERVO = 8'd9, SET_MOTOR_PWM = 8'd10, SET_MOTOR_DPS = 8'd14;
    localparam [2:0] IDLE = 3'd0, LEAD = 3'd1, HIGH = 3'd2, LOW = 3'd3, TRAIL = 3'd4, SPACE = 3'd5;

    // Every slot's value in one vector (32 bits each, unused bits zero), what was last sent, and its message.
    wire [32*6-1:0] value = {led, led_red, led_green, led_blue, 16'd0, servo_us,
                             24'd0, pwm_right, 24'd0, pwm_left, 16'd0, dps_right, 16'd0, dps_left};
    reg  [32*6-1:0] sent;    // written slot by slot with constant indices: a disabled slot's stays 0
    reg  [5:0]      unsent;  // set at reset: every enabled slot goes out once

    reg  [5:0] due;
    integer k;
    always @* for (k = 0; k < 6; k = k + 1) due[k] = ENABLE[k] && (unsent[k] || value[32*k +: 32] != sent[32*k +: 32]);

    // Round robin: the first due slot after the one served last.
    reg [2:0] last_slot, pick;
    reg       any_due;
    reg [3:0] candidate;
    integer step;
    always @* begin
        pick    = 3'd0;
        any_due = 1'b0;
        for (step = 6; step >= 1; step = step - 1) begin
            candidate = {1'b0, last_slot} + step[3:0];
            if (candidate >= 4'd6) candidate = candidate - 4'd6;
            if (due[candidate[2:0]]) begin
                pick    = candidate[2:0];
                any_due = 1'b1;
            end
        end
    end

    // A message goes out byte by byte, each byte picked from the slot's value as it was latched into `sent` when
    // the message began, so no message-wide shift register is needed.
    function automatic [7:0] message_byte(input [2:0] which, input [2:0] index, input [31:0] v);
        case (index)
            3'd0:    message_byte = ADDR;
            3'd1:    message_byte = (which <= 3'd1) ? SET_MOTOR_DPS : (which <= 3'd3) ? SET_MOTOR_PWM :
                                    (which == 3'd4) ? SET_SERVO : SET_LED;
            3'd2:    message_byte = (which == 3'd5) ? v[31:24] : (which == 3'd4) ? SERVO[7:0] :
                                    {7'd0, which[0]} + 8'd1;  // ports: MOTOR_LEFT 1, MOTOR_RIGHT 2
            3'd3:    message_byte = (which == 3'd5) ? v[23:16] : (which <= 3'd1) ? v[14:7] :
                                    (which <= 3'd3) ? v[7:0] : v[15:8];
            3'd4:    message_byte = (which == 3'd5) ? v[15:8] : (which <= 3'd1) ? {v[6:0], 1'b0} : v[7:0];
            default: message_byte = v[7:0];
        endcase
    endfunction

    function automatic [2:0] last_byte(input [2:0] which);
        case (which)
            3'd2, 3'd3: last_byte = 3'd3;
            3'd5:       last_byte = 3'd5;
            default:    last_byte = 3'd4;
        endcase
    endfunction

    reg [2:0]    state;
    reg [TW-1:0] timer;
    reg [2:0]    slot;        // the slot being sent
    reg [2:0]    byte_index;  // of its message
    reg [2:0]    bit_index;   // of that byte, MSB first
    reg [7:0]    shift;
    reg  [31:0]  held;       // the value of the slot being sent
    integer m;
    always @* begin
        held = 32'd0;
        for (m = 0; m < 6; m = m + 1) if (slot == m[2:0]) held = sent[32*m +: 32];
    end
    wire [7:0]   next_byte = message_byte(slot, byte_index + 3'd1, held);
    wire         timer_done = (timer == {TW{1'b0}});
    assign busy = (state != IDLE);

    always @(posedge clk) begin
        if (rst) begin
            sent       <= {32 * 6{1'b0}};
            unsent     <= 6'b111111;
            last_slot  <= 3'd5;
            state      <= SPACE;  // a guard time first: a reset may have cut a message short
            timer      <= GUARD[TW-1:0] - 1'b1;
            slot       <= 3'd0;
            byte_index <= 3'd0;
            bit_index  <= 3'd0;
            shift      <= 8'd0;
            sck        <= 1'b0;
            mosi       <= 1'b0;
            cs_n       <= 1'b1;
        end else begin
            if (!timer_done) timer <= timer - 1'b1;
            for (k = 0; k < 6; k = k + 1)
                if (ENABLE[k] && state == IDLE && any_due && pick == k[2:0]) sent[32*k +: 32] <= value[32*k +: 32];
            case (state)
                IDLE:
                    if (any_due) begin
                        unsent[pick]        <= 1'b0;
                        last_slot           <= pick;
                        slot                <= pick;
                        byte_index          <= 3'd0;
                        bit_index           <= 3'd0;
                        shift               <= ADDR;
                        mosi                <= ADDR[7];
                        cs_n                <= 1'b0;
                        timer               <= GUARD[TW-1:0] - 1'b1;
                        state               <= LEAD;
                    end
                LEAD, LOW:
                    if (timer_done) begin
                        sck   <= 1'b1;
                        timer <= HALF[TW-1:0] - 1'b1;
                        state <= HIGH;
                    end
                HIGH:
                    if (timer_done) begin
                        sck       <= 1'b0;
                        bit_index <= bit_index + 3'd1;
                        timer     <= HALF[TW-1:0] - 1'b1;
                        state     <= LOW;
                        if (bit_index != 3'd7) begin
                            shift <= shift << 1;
                            mosi  <= shift[6];
                        end else if (byte_index != last_byte(slot)) begin
                            byte_index <= byte_index + 3'd1;
                            shift      <= next_byte;
                            mosi       <= next_byte[7];
                        end else begin
                            timer <= GUARD[TW-1:0] - 1'b1;
                            state <= TRAIL;
                        end
                    end
                TRAIL:
                    if (timer_done) begin
                        cs_n  <= 1'b1;
                        mosi  <= 1'b0;
                        timer <= GUARD[TW-1:0] - 1'b1;
                        state <= SPACE;
                    end
                default:  // SPACE: cs_n high for a guard time before the next message
                    if (timer_done) state <= IDLE;
            endcase
        end
    end

endmodule

`default_nettype wire
