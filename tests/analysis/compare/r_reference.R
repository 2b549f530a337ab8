# The R side of the differential tests of benchlog compare: one process for every case.
# usage: Rscript r_reference.R CASES OUT
# timefix = FALSE: times are tied only when equal, as benchlog compares them (R's default
# also merges times within 1e-8 relative, which real logs' times sometimes are).
# A case is one line: id <TAB> kind <TAB> fields (numbers separated by commas):
#   km       times events            -> median lower upper (survfit, conf.type = "log")
#   logrank  times1 events1 times2 events2 -> chisq p (survdiff, rho = 0)
#   wilcox   x y                     -> estimate lower upper p (wilcox.test(y, x, exact = TRUE, conf.int = TRUE))
#   wilson   x n                     -> prop.test(x, n, correct = FALSE)$conf.int (Wilson's score interval)
#   holm/BH  p-values                -> adjusted p-values (p.adjust)
suppressPackageStartupMessages(library(survival))
args <- commandArgs(trailingOnly = TRUE)
lines <- readLines(args[1])
out <- character(length(lines))
nums <- function(s) as.numeric(strsplit(s, ",", fixed = TRUE)[[1]])
fmt <- function(v) paste(ifelse(is.na(v), "NA", sprintf("%.17g", v)), collapse = " ")
for (i in seq_along(lines)) {
  f <- strsplit(lines[i], "\t", fixed = TRUE)[[1]]
  id <- f[1]
  kind <- f[2]
  if (kind == "km") {
    fit <- survfit(Surv(nums(f[3]), nums(f[4])) ~ 1, timefix = FALSE)
    q <- quantile(fit, probs = 0.5)
    res <- c(q$quantile, q$lower, q$upper)
  } else if (kind == "logrank") {
    t1 <- nums(f[3]); e1 <- nums(f[4]); t2 <- nums(f[5]); e2 <- nums(f[6])
    g <- c(rep(1, length(t1)), rep(2, length(t2)))
    # survdiff's own fit: survival 3.5's survdiff(timefix = FALSE) hands timefix to
    # model.frame and fails.
    d <- survival:::survdiff.fit(Surv(c(t1, t2), c(e1, e2)), g, rho = 0)
    chisq <- (d$observed[1] - d$expected[1])^2 / d$var[1, 1]
    res <- c(chisq, pchisq(chisq, 1, lower.tail = FALSE))
  } else if (kind == "wilcox") {
    x <- nums(f[3]); y <- nums(f[4])
    w <- wilcox.test(y, x, exact = TRUE, conf.int = TRUE)
    res <- c(w$estimate, w$conf.int[1], w$conf.int[2], w$p.value)
  } else if (kind == "wilson") {
    res <- suppressWarnings(prop.test(as.numeric(f[3]), as.numeric(f[4]), correct = FALSE))$conf.int[1:2]
  } else {
    res <- p.adjust(nums(f[3]), method = kind)
  }
  out[i] <- paste(id, fmt(res))
}
writeLines(out, args[2])
