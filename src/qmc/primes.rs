//! The first 1024 primes, the bases of the Halton sequence.

/// The number of primes in [`PRIMES`].
pub const PRIME_COUNT: usize = 1024;

/// The first 1024 primes, `2, 3, 5, …, 8161`: dimension `k` of the Halton sequence uses base
/// `PRIMES[k]`.
///
/// PBRT ships 1000 primes and Mitsuba 1024; the table is computed at compile time by trial
/// division (a test checks it against a sieve of Eratosthenes).
///
/// ```
/// use vzorek::qmc::PRIMES;
/// assert_eq!(&PRIMES[..5], &[2, 3, 5, 7, 11]);
/// assert_eq!(PRIMES[1023], 8161);
/// ```
pub const PRIMES: [u32; PRIME_COUNT] = first_primes();

/// Trial division by the primes found so far, up to the square root of the candidate.
const fn first_primes() -> [u32; PRIME_COUNT] {
    let mut primes = [0u32; PRIME_COUNT];
    let mut count = 0;
    let mut candidate = 2u32;
    while count < PRIME_COUNT {
        let mut is_prime = true;
        let mut k = 0;
        while k < count {
            let p = primes[k];
            if p * p > candidate {
                break;
            }
            if candidate.is_multiple_of(p) {
                is_prime = false;
                break;
            }
            k += 1;
        }
        if is_prime {
            primes[count] = candidate;
            count += 1;
        }
        candidate += 1;
    }
    primes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primes_match_a_sieve_of_eratosthenes() {
        const LIMIT: usize = 8162;
        let mut composite = [false; LIMIT];
        let mut found = 0;
        for n in 2..LIMIT {
            if composite[n] {
                continue;
            }
            assert_eq!(PRIMES[found], n as u32, "prime number {found}");
            found += 1;
            let mut multiple = n * n;
            while multiple < LIMIT {
                composite[multiple] = true;
                multiple += n;
            }
        }
        assert_eq!(found, PRIME_COUNT);
    }
}
