# Loads databases as Planner Arena's R version does (RSQLite + dplyr; the shape
# of the contract is in ../shared/notes/dialects.md, "Planner Arena") and draws
# one ggplot2 plot per run attribute, one PDF page each (the progress table is
# loaded and joined, not drawn: its scatter plots would cost minutes; the plots
# of the corpus and dialect databases are built but only the fixtures are rendered).
#   Rscript planner_arena_load.R LIST OUTDIR   (LIST: one database path per line)
# Fails (exit 1) when a database does not load this way or a plot cannot be
# drawn; a warning from RSQLite (a column of mixed types coerced) is a failure too.
suppressPackageStartupMessages({
  library(DBI)
  library(RSQLite)
  library(dplyr)
  library(ggplot2)
})

load_benchmark <- function(path) {
  con <- dbConnect(SQLite(), path, flags = SQLITE_RO)
  on.exit(dbDisconnect(con))
  missing <- setdiff(c("experiments", "plannerConfigs", "enums", "runs", "progress"), dbListTables(con))
  if (length(missing) > 0) stop("no table ", paste(missing, collapse = ", "))
  experiments <- dbGetQuery(con, "SELECT * FROM experiments")
  planners <- dbGetQuery(con, "SELECT * FROM plannerConfigs") %>%
    mutate(name = sub("^(geometric|control)_", "", name))
  enums <- dbGetQuery(con, "SELECT * FROM enums")
  runs <- dbGetQuery(con, "SELECT * FROM runs")
  progress <- dbGetQuery(con, "SELECT * FROM progress")
  # The 12 fixed experiments columns come first; the rest are benchmark parameters.
  params <- names(experiments)[-(1:12)]
  # id, experimentid, plannerid; the rest are the attributes.
  attributes <- names(runs)[-(1:3)]
  runs <- runs %>%
    inner_join(planners %>% select(id, .planner = name), by = c(plannerid = "id")) %>%
    inner_join(experiments %>% select(all_of(c("id", "name", params))) %>% rename(.experiment = name),
               by = c(experimentid = "id"), suffix = c("", ".parameter"))
  # Every enum whose name is a run column: a factor labelled by its descriptions.
  for (e in intersect(unique(enums$name), attributes)) {
    values <- enums %>% filter(name == e) %>% arrange(value)
    runs[[e]] <- factor(runs[[e]], levels = values$value, labels = values$description)
  }
  progress <- progress %>% inner_join(runs %>% select(id, .planner, .experiment), by = c(runid = "id"))
  list(runs = runs, progress = progress, attributes = attributes,
       progress_attributes = names(progress)[-(1:2)][!names(progress)[-(1:2)] %in% c(".planner", ".experiment")],
       params = params)
}

attribute_plot <- function(runs, a) {
  label <- gsub("_", " ", a)
  v <- runs[[a]]
  # No runs (a planner block of 0 runs): an empty plot, as Planner Arena shows nothing.
  if (nrow(runs) == 0) return(ggplot() + labs(x = "planner", y = label))
  if (all(is.na(v))) return(ggplot(runs, aes(x = .planner)) + geom_bar() + labs(x = "planner", y = paste(label, "(no values)")))
  if (is.factor(v) || is.character(v)) {
    ggplot(runs, aes(x = .planner, fill = .data[[a]])) + geom_bar() + labs(x = "planner", fill = label)
  } else {
    ggplot(runs, aes(x = .planner, y = .data[[a]])) + geom_boxplot(na.rm = TRUE) + labs(x = "planner", y = label)
  }
}

args <- commandArgs(trailingOnly = TRUE)
dbs <- readLines(args[1])
dir.create(args[2], showWarnings = FALSE, recursive = TRUE)
failed <- 0
plots <- 0
drawn <- 0
for (path in dbs) {
  out <- file.path(args[2], paste0(sub("\\.[^.]*$", "", basename(path)), ".pdf"))
  status <- tryCatch(withCallingHandlers({
    b <- load_benchmark(path)
    pdf(out, width = 6, height = 4)
    # The corpus and dialect plots are built (data, statistics, scales: where a
    # column of the wrong type fails) but not rendered, to keep the test short.
    draw <- startsWith(basename(path), "fixture-")
    for (a in b$attributes) {
      p <- attribute_plot(b$runs, a) + ggtitle(a)
      if (draw) print(p) else invisible(ggplot_build(p))
      plots <- plots + 1
      drawn <- drawn + draw
    }
    dev.off()
    "ok"
  }, warning = function(w) {
    # ggplot2 notes about dropped rows are fine; RSQLite's type coercion is not.
    if (grepl("mixed type|coercing", conditionMessage(w))) stop(conditionMessage(w))
    invokeRestart("muffleWarning")
  }), error = function(e) conditionMessage(e))
  if (status != "ok") {
    while (dev.cur() > 1) dev.off()
    cat(sprintf("FAIL %s: %s\n", path, status))
    failed <- failed + 1
  }
}
cat(sprintf("planner arena: %d databases, %d plots built, %d of them drawn, %d failures\n", length(dbs), plots, drawn, failed))
quit(status = if (failed > 0 || length(dbs) == 0) 1 else 0)
