package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.Locale;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** The stroke file's fast decimal parse gives Double.parseDouble's value bit for bit, and its errors. */
class XmlDecimalTest {
    @Test void short_decimals_parse_to_the_same_bits_as_parseDouble() {
        Random r = new Random(16);
        for (int i = 0; i < 200_000; i++) {
            int decimals = r.nextInt(8);
            double x = (r.nextDouble() - 0.3) * Math.pow(10, r.nextInt(9));
            String s = String.format(Locale.ROOT, "%." + decimals + "f", x);
            same(s);
        }
        for (String s : new String[] {"0", "-0", "-0.0", "0.1", "0.3", "1.0", "648.5", "0.79", "123456789012345", "1234567890123456",
                "9007199254740993", "0.000000000000001", "12345678.1234567", "1e3", "1.", ".5", "+1.5", " 2.5", "1.7976931348623157E308",
                "00012.500", "4.35", "2.675", "1.005"}) {
            same(s);
        }
    }

    @Test void what_parseDouble_refuses_is_still_refused() {
        for (String s : new String[] {"", "-", "1.2.3", "abc", "1,5", "--1"})
            assertThatThrownBy(() -> XmlAttributes.parseDecimal(s)).as(s).isInstanceOf(NumberFormatException.class);
    }

    private static void same(String s) {
        assertThat(Double.doubleToRawLongBits(XmlAttributes.parseDecimal(s))).as(s)
                .isEqualTo(Double.doubleToRawLongBits(Double.parseDouble(s)));
    }
}
