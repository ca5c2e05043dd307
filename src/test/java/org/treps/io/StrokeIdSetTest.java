package org.treps.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.HashMap;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** The packed duplicate finder against a plain HashMap on seeded ids, small and large. */
class StrokeIdSetTest {
    @Test void findsTheSameDuplicatesAsAHashMapAcrossAMillionIds() {
        Random rnd = new Random(99);
        StrokeIdSet set = new StrokeIdSet();
        Map<Integer, Integer> firstLine = new HashMap<>();
        int[] expected = null; // {id, line} of the earliest-line repeat of a large id
        Integer eagerRepeatLine = null;
        for (int line = 1; line <= 1_000_000; line++) {
            // mostly large ids (the sorted path), some small (the bit set), a few repeats of each
            int id = rnd.nextInt(50) == 0 ? rnd.nextInt(1 << 20) : (1 << 24) + rnd.nextInt(Integer.MAX_VALUE - (1 << 24));
            boolean fresh = set.add(id, line);
            boolean naiveFresh = firstLine.putIfAbsent(id, line) == null;
            if (id < (1 << 24)) {
                assertThat(fresh).as("small id %d on line %d", id, line).isEqualTo(naiveFresh);
                if (!naiveFresh && eagerRepeatLine == null) eagerRepeatLine = line;
            } else {
                assertThat(fresh).isTrue(); // large ids are judged at the end
                if (!naiveFresh && expected == null) expected = new int[] {id, line};
            }
        }
        assertThat(eagerRepeatLine).isNotNull();
        assertThat(expected).as("the seed gives a large repeat").isNotNull();
        assertThat(set.firstDuplicate()).containsExactly(expected);
    }

    @Test void distinctLargeIdsHaveNoDuplicate() {
        StrokeIdSet set = new StrokeIdSet();
        for (int i = 0; i < 10_000; i++) set.add(Integer.MAX_VALUE - i * 7, i + 1);
        assertThat(set.firstDuplicate()).isNull();
    }
}
