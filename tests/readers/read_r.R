# Loads every CSV file of a batch with R's read.csv and readr::read_csv, default
# options, in one process, and writes what each reader made of it.
#   Rscript read_r.R LIST OUT
# LIST: one CSV path per line. OUT: per file and reader a line
# "FILE<TAB>path<TAB>reader", then "ERROR<TAB>message" or per column
# "COL<TAB>name<TAB>class" and "VAL<TAB>v1<TAB>v2...": NA as "~", numbers with
# 17 significant digits (NaN, Inf, -Inf as R prints them), logicals as T/F,
# text as "=" and the text with \, tab, LF and CR escaped. suite.py reads it.
suppressPackageStartupMessages(library(readr))

escape <- function(x) {
  x <- gsub("\\", "\\\\", x, fixed = TRUE)
  x <- gsub("\t", "\\t", x, fixed = TRUE)
  x <- gsub("\n", "\\n", x, fixed = TRUE)
  gsub("\r", "\\r", x, fixed = TRUE)
}

encode <- function(v) {
  if (length(v) == 0) return(character(0))  # paste0 would give one "="
  if (inherits(v, "POSIXct")) {
    out <- paste0("=", format(v, "%Y-%m-%d %H:%M:%OS6", tz = "UTC"))
  } else if (inherits(v, "Date") || inherits(v, "hms") || inherits(v, "difftime")) {
    out <- paste0("=", escape(as.character(v)))
  } else if (is.logical(v)) {
    out <- ifelse(v, "T", "F")
  } else if (is.integer(v)) {
    out <- as.character(v)
  } else if (is.numeric(v)) {
    out <- sprintf("%.17g", v)
  } else {
    out <- paste0("=", escape(as.character(v)))
  }
  out[is.na(v) & !is.nan(v)] <- "~"
  out
}

args <- commandArgs(trailingOnly = TRUE)
files <- readLines(args[1])
out <- file(args[2], open = "wb")
cat(sprintf("VERSION\tR\t%s\nVERSION\treadr\t%s\n", paste(R.version$major, R.version$minor, sep = "."), as.character(packageVersion("readr"))), file = out)
for (path in files) {
  readers <- list(
    read.csv = function(p) read.csv(p),
    readr = function(p) as.data.frame(read_csv(p, show_col_types = FALSE, progress = FALSE))
  )
  for (reader in names(readers)) {
    cat(sprintf("FILE\t%s\t%s\n", path, reader), file = out)
    df <- tryCatch(suppressWarnings(readers[[reader]](path)), error = function(e) e)
    if (inherits(df, "error")) {
      cat(sprintf("ERROR\t%s\n", escape(conditionMessage(df))), file = out)
      next
    }
    for (k in seq_along(df)) {
      v <- df[[k]]
      cat(sprintf("COL\t%s\t%s\n", escape(names(df)[k]), class(v)[1]), file = out)
      cat("VAL", encode(v), sep = "\t", file = out)
      cat("\n", file = out)
    }
  }
}
close(out)
