// The emulator's register map (firmware/emu/atmega1284p.hpp) against
// avr-libc's header for the device, value by value.
#include <gtest/gtest.h>

#include "emu/atmega1284p.hpp"

// avr-libc's header gives data-space addresses when read as assembler.
#define _SFR_IO8(address) ((address) + 0x20)
#define _SFR_MEM8(address) (address)
#define _SFR_IO16(address) ((address) + 0x20)
#define _SFR_MEM16(address) (address)
#define _VECTOR(n) n
#define _AVR_IO_H_ 1
#include RONNY_AVR_IO_HEADER

namespace {

using namespace ronny::emu::mega;

TEST(RegisterMap, AddressesMatchAvrLibc)
{
    for (int port = 0; port < kPortCount; ++port) {
        EXPECT_EQ(pinOf(port), PINA + 3 * port);
        EXPECT_EQ(ddrOf(port), DDRA + 3 * port);
        EXPECT_EQ(portOf(port), PORTA + 3 * port);
    }
    EXPECT_EQ(pcmskOf(0), PCMSK0);
    EXPECT_EQ(pcmskOf(1), PCMSK1);
    EXPECT_EQ(pcmskOf(2), PCMSK2);
    EXPECT_EQ(pcmskOf(3), PCMSK3);
    EXPECT_EQ(kMcucr, MCUCR);
    EXPECT_EQ(kEifr, EIFR);
    EXPECT_EQ(kEimsk, EIMSK);
    EXPECT_EQ(kEicra, EICRA);
    EXPECT_EQ(kPcifr, PCIFR);
    EXPECT_EQ(kPcicr, PCICR);
    const int tifr[4] = {TIFR0, TIFR1, TIFR2, TIFR3}, timsk[4] = {TIMSK0, TIMSK1, TIMSK2, TIMSK3};
    for (int timer = 0; timer < 4; ++timer) {
        EXPECT_EQ(tifrOf(timer), tifr[timer]);
        EXPECT_EQ(timskOf(timer), timsk[timer]);
    }
    EXPECT_EQ(kGtccr, GTCCR);
    EXPECT_EQ(kTccr0a, TCCR0A);
    EXPECT_EQ(kTccr0b, TCCR0B);
    EXPECT_EQ(kTcnt0, TCNT0);
    EXPECT_EQ(kOcr0a, OCR0A);
    EXPECT_EQ(kOcr0b, OCR0B);
    EXPECT_EQ(kTccr1a, TCCR1A);
    EXPECT_EQ(kTccr1b, TCCR1B);
    EXPECT_EQ(kTccr1c, TCCR1C);
    EXPECT_EQ(kTcnt1, TCNT1L);
    EXPECT_EQ(kIcr1, ICR1L);
    EXPECT_EQ(kOcr1a, OCR1AL);
    EXPECT_EQ(kOcr1b, OCR1BL);
    EXPECT_EQ(kTccr2a, TCCR2A);
    EXPECT_EQ(kTccr2b, TCCR2B);
    EXPECT_EQ(kTcnt2, TCNT2);
    EXPECT_EQ(kOcr2a, OCR2A);
    EXPECT_EQ(kOcr2b, OCR2B);
    EXPECT_EQ(kAssr, ASSR);
    EXPECT_EQ(kTccr3a, TCCR3A);
    EXPECT_EQ(kTccr3b, TCCR3B);
    EXPECT_EQ(kTccr3c, TCCR3C);
    EXPECT_EQ(kTcnt3, TCNT3L);
    EXPECT_EQ(kIcr3, ICR3L);
    EXPECT_EQ(kOcr3a, OCR3AL);
    EXPECT_EQ(kOcr3b, OCR3BL);
    EXPECT_EQ(kAdcl, ADCL);
    EXPECT_EQ(kAdch, ADCH);
    EXPECT_EQ(kAdcsra, ADCSRA);
    EXPECT_EQ(kAdcsrb, ADCSRB);
    EXPECT_EQ(kAdmux, ADMUX);
    EXPECT_EQ(kDidr0, DIDR0);
    EXPECT_EQ(kDidr1, DIDR1);
    EXPECT_EQ(kAcsr, ACSR);
    EXPECT_EQ(kUcsr0a, UCSR0A);
    EXPECT_EQ(kUcsr0b, UCSR0B);
    EXPECT_EQ(kUcsr0c, UCSR0C);
    EXPECT_EQ(kUbrr0l, UBRR0L);
    EXPECT_EQ(kUbrr0h, UBRR0H);
    EXPECT_EQ(kUdr0, UDR0);
    EXPECT_EQ(kTwbr, TWBR);
    EXPECT_EQ(kTwsr, TWSR);
    EXPECT_EQ(kTwar, TWAR);
    EXPECT_EQ(kTwdr, TWDR);
    EXPECT_EQ(kTwcr, TWCR);
    EXPECT_EQ(kTwamr, TWAMR);
    EXPECT_EQ(kRamEnd, RAMEND);
}

TEST(RegisterMap, BitsMatchAvrLibc)
{
    EXPECT_EQ(kMcucrPud, PUD);
    EXPECT_EQ(kGtccrPsrsync, PSRSYNC);
    EXPECT_EQ(kGtccrPsrasy, PSRASY);
    EXPECT_EQ(kTov, TOV1);
    EXPECT_EQ(kOcfA, OCF1A);
    EXPECT_EQ(kOcfB, OCF1B);
    EXPECT_EQ(kIcf, ICF1);
    EXPECT_EQ(kAdps0, ADPS0);
    EXPECT_EQ(kAdie, ADIE);
    EXPECT_EQ(kAdif, ADIF);
    EXPECT_EQ(kAdate, ADATE);
    EXPECT_EQ(kAdsc, ADSC);
    EXPECT_EQ(kAden, ADEN);
    EXPECT_EQ(kAdlar, ADLAR);
    EXPECT_EQ(kRefs0, REFS0);
    EXPECT_EQ(kRefs1, REFS1);
    EXPECT_EQ(kAcme, ACME);
    EXPECT_EQ(kAcis0, ACIS0);
    EXPECT_EQ(kAcis1, ACIS1);
    EXPECT_EQ(kAcic, ACIC);
    EXPECT_EQ(kAcie, ACIE);
    EXPECT_EQ(kAci, ACI);
    EXPECT_EQ(kAco, ACO);
    EXPECT_EQ(kAcbg, ACBG);
    EXPECT_EQ(kAcd, ACD);
    EXPECT_EQ(kMpcm, MPCM0);
    EXPECT_EQ(kU2x, U2X0);
    EXPECT_EQ(kUpe, UPE0);
    EXPECT_EQ(kDor, DOR0);
    EXPECT_EQ(kFe, FE0);
    EXPECT_EQ(kUdre, UDRE0);
    EXPECT_EQ(kTxc, TXC0);
    EXPECT_EQ(kRxc, RXC0);
    EXPECT_EQ(kTxb8, TXB80);
    EXPECT_EQ(kRxb8, RXB80);
    EXPECT_EQ(kUcsz2, UCSZ02);
    EXPECT_EQ(kTxen, TXEN0);
    EXPECT_EQ(kRxen, RXEN0);
    EXPECT_EQ(kUdrie, UDRIE0);
    EXPECT_EQ(kTxcie, TXCIE0);
    EXPECT_EQ(kRxcie, RXCIE0);
    EXPECT_EQ(kUcsz0, UCSZ00);
    EXPECT_EQ(kUsbs, USBS0);
    EXPECT_EQ(kUpm0, UPM00);
    EXPECT_EQ(kUmsel0, UMSEL00);
    EXPECT_EQ(kTwie, TWIE);
    EXPECT_EQ(kTwen, TWEN);
    EXPECT_EQ(kTwwc, TWWC);
    EXPECT_EQ(kTwsto, TWSTO);
    EXPECT_EQ(kTwsta, TWSTA);
    EXPECT_EQ(kTwea, TWEA);
    EXPECT_EQ(kTwint, TWINT);
    EXPECT_EQ(kTwgce, TWGCE);
}

TEST(RegisterMap, VectorsMatchAvrLibc)
{
    EXPECT_EQ(vector::kInt0, INT0_vect_num);
    EXPECT_EQ(vector::kInt1, INT1_vect_num);
    EXPECT_EQ(vector::kInt2, INT2_vect_num);
    EXPECT_EQ(vector::kPcint0, PCINT0_vect_num);
    EXPECT_EQ(vector::kTimer2CompA, TIMER2_COMPA_vect_num);
    EXPECT_EQ(vector::kTimer2CompB, TIMER2_COMPB_vect_num);
    EXPECT_EQ(vector::kTimer2Ovf, TIMER2_OVF_vect_num);
    EXPECT_EQ(vector::kTimer1Capt, TIMER1_CAPT_vect_num);
    EXPECT_EQ(vector::kTimer1CompA, TIMER1_COMPA_vect_num);
    EXPECT_EQ(vector::kTimer1CompB, TIMER1_COMPB_vect_num);
    EXPECT_EQ(vector::kTimer1Ovf, TIMER1_OVF_vect_num);
    EXPECT_EQ(vector::kTimer0CompA, TIMER0_COMPA_vect_num);
    EXPECT_EQ(vector::kTimer0CompB, TIMER0_COMPB_vect_num);
    EXPECT_EQ(vector::kTimer0Ovf, TIMER0_OVF_vect_num);
    EXPECT_EQ(vector::kUsart0Rx, USART0_RX_vect_num);
    EXPECT_EQ(vector::kUsart0Udre, USART0_UDRE_vect_num);
    EXPECT_EQ(vector::kUsart0Tx, USART0_TX_vect_num);
    EXPECT_EQ(vector::kAnalogComp, ANALOG_COMP_vect_num);
    EXPECT_EQ(vector::kAdc, ADC_vect_num);
    EXPECT_EQ(vector::kTwi, TWI_vect_num);
    EXPECT_EQ(vector::kTimer3Capt, TIMER3_CAPT_vect_num);
    EXPECT_EQ(vector::kTimer3CompA, TIMER3_COMPA_vect_num);
    EXPECT_EQ(vector::kTimer3CompB, TIMER3_COMPB_vect_num);
    EXPECT_EQ(vector::kTimer3Ovf, TIMER3_OVF_vect_num);
}

} // namespace
