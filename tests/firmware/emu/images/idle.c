/* Test image: does nothing, forever; built for a different MCU it is the
 * "wrong device" image. */
int main(void)
{
    for (;;) {
    }
}
