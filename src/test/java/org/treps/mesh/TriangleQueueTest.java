package org.treps.mesh;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** {@link TriangleQueue} against a plain map of ids to keys, sorted: largest key first, equal keys by ascending id. */
class TriangleQueueTest {
    @Test void pops_in_the_total_order_through_puts_moves_and_removals() {
        Random rnd = new Random(31);
        TriangleQueue queue = new TriangleQueue();
        Map<Integer, Double> naive = new HashMap<>();
        for (int op = 0; op < 200_000; op++) {
            int t = rnd.nextInt(3000);
            // few distinct keys, so ties are common and the id order is what decides them
            double k = rnd.nextInt(50) / 8.0;
            switch (rnd.nextInt(6)) {
                case 0, 1, 2 -> {
                    queue.put(t, k);
                    naive.put(t, k);
                }
                case 3 -> {
                    queue.remove(t);
                    naive.remove(t);
                }
                default -> {
                    if (naive.isEmpty()) continue;
                    int expected = first(naive);
                    assertThat(queue.top()).as("op %d", op).isEqualTo(expected);
                    assertThat(queue.topKey()).isEqualTo(naive.get(expected));
                    assertThat(queue.pop()).isEqualTo(expected);
                    naive.remove(expected);
                }
            }
            assertThat(queue.size()).isEqualTo(naive.size());
            assertThat(queue.contains(t)).isEqualTo(naive.containsKey(t));
        }
        List<Integer> rest = new ArrayList<>(naive.keySet());
        rest.sort(order(naive));
        for (int expected : rest) assertThat(queue.pop()).isEqualTo(expected);
        assertThat(queue.size()).isZero();
    }

    private static int first(Map<Integer, Double> keys) {
        return keys.keySet().stream().min(order(keys)).orElseThrow();
    }

    private static Comparator<Integer> order(Map<Integer, Double> keys) {
        return Comparator.<Integer>comparingDouble(keys::get).reversed().thenComparing(Comparator.naturalOrder());
    }
}
